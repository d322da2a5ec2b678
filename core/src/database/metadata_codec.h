// The metadata section (layout in database_format.h, namespace meta).
#pragma once

#include "chromocap/database.h"

#include <cstddef>
#include <span>
#include <vector>

namespace chromocap::detail {

Status encodeMetadata(const DatabaseMetadata& metadata, std::vector<std::byte>& out);
// On failure the message says what is wrong, without the source name.
Status decodeMetadata(std::span<const std::byte> bytes, DatabaseMetadata& out);

}  // namespace chromocap::detail
