// The tests' X server: Xvfb picks a free display itself and cleans up after itself, so runs that
// follow each other on one machine never run out of display numbers.
#include <doctest/doctest.h>

#include <sys/stat.h>

#include <string>

#include "xvfb_display.hpp"

using lastmile::bridge::testing::XvfbDisplay;

namespace {

// the inode of `path`, or 0 when there is none
ino_t inode_of(const std::string& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 ? info.st_ino : 0;
}

}  // namespace

TEST_CASE("two X servers at once get their own displays and each removes its socket when stopped") {
  XvfbDisplay first(320, 240);
  XvfbDisplay second(320, 240, 2);
  CHECK(first.display() != second.display());
  const ino_t socket = inode_of(first.socket_path());
  REQUIRE_MESSAGE(socket != 0, "no socket at ", first.socket_path());

  CHECK(first.stop() == 0);
  CHECK(first.stop() == -1);
  // a server killed with SIGKILL leaves its socket; a server a parallel test starts may take
  // the number at once, with a socket of its own
  CHECK(inode_of(first.socket_path()) != socket);
  CHECK(inode_of(second.socket_path()) != 0);
}
