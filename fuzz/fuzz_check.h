// Shared by the fuzz targets: a property that must hold for every input. A violation prints
// what broke and aborts, so libFuzzer saves the input as a crash (a bug in our code, not bad
// input: bad input must come back as an error Status, which the targets accept).
#pragma once

#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(cond)                                                                  \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "%s:%d: fuzz property failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)
