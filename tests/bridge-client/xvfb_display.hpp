#pragma once
// An Xvfb X server for the bridge tests on a display number no other server holds, stopped at
// scope exit.
//
// Xvfb picks the number itself (-displayfd): it binds the first display whose socket no live
// server holds and writes the number back on a pipe once it accepts clients. It takes no lock
// file that way, so the lock files and sockets that killed servers leave in /tmp never keep a
// test from a display. The server is stopped with SIGTERM, so it removes its own socket.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/child_process.hpp"

namespace lastmile::bridge::testing {

class XvfbDisplay {
 public:
  // `screens` X screens of `width_px` x `height_px` at 24 bits each
  XvfbDisplay(int width_px, int height_px, int screens = 1) {
    int number_pipe[2];
    REQUIRE(pipe(number_pipe) == 0);
    // only Xvfb keeps the write end: children started later must not hold the pipe open
    fcntl(number_pipe[0], F_SETFD, FD_CLOEXEC);
    std::vector<std::string> args{"-displayfd", std::to_string(number_pipe[1])};
    for (int screen = 0; screen < screens; ++screen) {
      args.insert(args.end(), {"-screen", std::to_string(screen),
                               std::to_string(width_px) + "x" + std::to_string(height_px) + "x24"});
    }
    args.insert(args.end(), {"-nolisten", "tcp"});
    server_ = std::make_unique<lastmile::testing::ChildProcess>("/usr/bin/Xvfb", args);
    close(number_pipe[1]);
    std::string number = read_number(number_pipe[0], std::chrono::seconds(20));
    close(number_pipe[0]);
    if (number.empty()) {
      server_->pump(200);
      FAIL("Xvfb did not report a display within 20 s; its output:\n", server_->text);
    }
    display_ = ":" + number;
  }
  XvfbDisplay(const XvfbDisplay&) = delete;
  XvfbDisplay& operator=(const XvfbDisplay&) = delete;
  ~XvfbDisplay() { stop(); }

  // the DISPLAY value
  const std::string& display() const { return display_; }
  // the server's socket in the file system
  std::string socket_path() const { return "/tmp/.X11-unix/X" + display_.substr(1); }

  // stops the server with SIGTERM, so it removes its socket; its exit status (0 when it shut
  // down cleanly), or -1 when it was stopped before
  int stop() {
    if (!server_ || server_->pid <= 0) return -1;
    return server_->stop(SIGTERM);
  }

 private:
  // the digits Xvfb writes on `fd` up to its newline, or "" when none came within `timeout`
  static std::string read_number(int fd, std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    std::string number;
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (left.count() <= 0) return "";
      pollfd input{fd, POLLIN, 0};
      if (poll(&input, 1, static_cast<int>(left.count())) <= 0) return "";
      char c = 0;
      if (read(fd, &c, 1) != 1) return "";  // Xvfb ended without a number
      if (c == '\n') return number;
      if (c < '0' || c > '9') return "";
      number += c;
    }
  }

  std::unique_ptr<lastmile::testing::ChildProcess> server_;
  std::string display_;
};

}  // namespace lastmile::bridge::testing
