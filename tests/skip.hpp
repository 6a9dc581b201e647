// A test case that cannot run on this machine says so to ctest: the
// "SKIPPED:" line matches the SKIP_REGULAR_EXPRESSION every Catch2 test case
// is registered with (tests/CMakeLists.txt), so it is counted as skipped,
// never as passed.
#pragma once

#include <cstdio>

#define GLIM_SKIP(why)                              \
    do {                                            \
        std::printf("SKIPPED: %s\n", (why));        \
        std::fflush(stdout);                        \
        return;                                     \
    } while (false)
