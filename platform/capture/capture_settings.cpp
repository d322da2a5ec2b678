#include "chromocap/platform/capture/capture_settings.h"

#include <sstream>

namespace chromocap::platform {

std::string AppliedSettings::describe() const {
  std::ostringstream s;
  s << width << "x" << height << " " << pixelFormatName(format) << " @" << fps << " fps";
  auto list = [&](const char* label, const std::vector<std::string>& items) {
    if (items.empty()) return;
    s << "; " << label << ":";
    for (const auto& i : items) s << " " << i;
  };
  list("set", applied);
  list("missing", missing);
  list("refused", failed);
  return s.str();
}

}  // namespace chromocap::platform
