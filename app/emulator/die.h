#pragma once
// How rins-emulator refuses (a bad option, a transport it cannot open): the
// message on stderr and exit code 2, as a bad command line.

#include <cstdio>
#include <cstdlib>
#include <string>

namespace rinscal::emulator {

[[noreturn]] inline void die(const std::string& msg) {
  std::fprintf(stderr, "rins-emulator: %s\n", msg.c_str());
  std::exit(2);
}

}  // namespace rinscal::emulator
