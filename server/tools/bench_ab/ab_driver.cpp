// The driver of scripts/bench-sim-ab.sh: loads two builds of the model (shared objects made from
// ab_kernel.cpp) and times them run by run in turn. A shared machine drifts by tens of per cent
// between minutes; the drift cancels in the ratio of two runs side by side, so the median of
// those ratios says which build is faster where two separate benchmark runs cannot.
#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using RunFn = double (*)(const char*, int, double*);
using CasesFn = int (*)();
using NameFn = const char* (*)(int);
using StepsFn = long (*)();

/// One build: the kernel's functions.
struct Build {
  RunFn run = nullptr;
  CasesFn cases = nullptr;
  NameFn case_name = nullptr;
  StepsFn steps = nullptr;
};

bool open_build(const char* path, Build& out) {
  // local and deep binding: each object keeps its own copy of the model
  void* handle = dlopen(path, RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
  if (handle == nullptr) {
    std::fprintf(stderr, "bench-sim-ab: %s\n", dlerror());
    return false;
  }
  out.run = reinterpret_cast<RunFn>(dlsym(handle, "lastmile_ab_run"));
  out.cases = reinterpret_cast<CasesFn>(dlsym(handle, "lastmile_ab_cases"));
  out.case_name = reinterpret_cast<NameFn>(dlsym(handle, "lastmile_ab_case_name"));
  out.steps = reinterpret_cast<StepsFn>(dlsym(handle, "lastmile_ab_steps"));
  if (out.run == nullptr || out.cases == nullptr || out.case_name == nullptr ||
      out.steps == nullptr) {
    std::fprintf(stderr, "bench-sim-ab: %s lacks the kernel's functions\n", path);
    return false;
  }
  return true;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: lastmile-ab-driver BASE.so NEW.so SHIPS_DIR RUNS\n");
    return 2;
  }
  Build base;
  Build work;
  if (!open_build(argv[1], base) || !open_build(argv[2], work)) return 1;
  const int runs = std::atoi(argv[4]);
  if (runs < 3) {
    std::fprintf(stderr, "bench-sim-ab: RUNS must be at least 3\n");
    return 2;
  }
  const int cases = work.cases();
  // both objects are built from the same kernel source: its cases and steps are one list
  std::printf("%d runs of %ld RK4 steps per case and build, in turn; times in ms\n", runs,
              work.steps());
  for (int c = 0; c < cases; ++c) {
    std::vector<double> t_base;
    std::vector<double> t_work;
    std::vector<double> ratio;
    double north_base = 0.0;
    double north_work = 0.0;
    for (int r = 0; r < runs; ++r) {
      north_base = 0.0;
      north_work = 0.0;
      t_base.push_back(base.run(argv[3], c, &north_base));
      t_work.push_back(work.run(argv[3], c, &north_work));
      ratio.push_back(t_work.back() / t_base.back());
    }
    std::printf("%s\n  base: best %.3f median %.3f   new: best %.3f median %.3f\n",
                work.case_name(c), quantile(t_base, 0.0), quantile(t_base, 0.5),
                quantile(t_work, 0.0), quantile(t_work, 0.5));
    std::printf("  new / base, median of %d side-by-side runs: %.3f (quartiles %.3f, %.3f)%s\n",
                runs, quantile(ratio, 0.5), quantile(ratio, 0.25), quantile(ratio, 0.75),
                north_base == north_work ? "; the same final state" : "");
    if (north_base != north_work) {
      std::printf("  final north positions differ: %.17g and %.17g m\n", north_base, north_work);
    }
  }
  return 0;
}
