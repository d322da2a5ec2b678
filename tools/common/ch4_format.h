// printf-style formatting into a std::string, for the chapter-4 report files.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace chromocap::eval::ch4 {

// Output longer than 1 KB is truncated (report lines are far shorter).
inline std::string format(const char* f, ...) __attribute__((format(printf, 1, 2)));
inline std::string format(const char* f, ...) {
  char buffer[1024];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buffer, sizeof buffer, f, args);
  va_end(args);
  return buffer;
}

}  // namespace chromocap::eval::ch4
