// Files that appear complete or not at all: written to `<path>.tmp.<pid>`, fsync'd, renamed
// over `path`, and the directory fsync'd so the rename survives a power cut. On any failure
// the temporary file is removed and an existing file at `path` is left untouched.
#pragma once

#include "chromocap/database_writer.h"
#include "chromocap/status.h"

#include <cstddef>
#include <functional>
#include <span>
#include <string>

namespace chromocap::platform {

Status writeFileAtomically(const std::string& path, std::span<const std::byte> bytes);

// Streaming: `produce` writes the content through the sink it is given, in as many pieces as it
// likes; a non-ok Status from `produce` (or from a failed write) abandons the file.
using ContentProducer = std::function<Status(const ByteSink& sink)>;
Status writeFileAtomically(const std::string& path, const ContentProducer& produce);

// The builder's way out: DatabaseWriter::serialise streamed into writeFileAtomically.
Status writeDatabaseFile(const std::string& path, const DatabaseWriter& writer);

}  // namespace chromocap::platform
