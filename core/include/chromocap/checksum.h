// CRC-32C (Castagnoli), the checksum of the database file (docs/DATABASE_FORMAT.md).
//
// Portable table-driven code (slicing-by-8, about 1-2 GB/s on the development machine), so the
// same bytes give the same value on every target and no CPU feature is assumed. Chosen over a
// 64-bit hash because the file's sections are at most some hundred MB: a 32-bit CRC detects
// every burst error up to 32 bits and any random corruption with probability 1 - 2^-32.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace chromocap {

// CRC-32C of `bytes`. To checksum data in pieces, pass the previous result as `previous`:
// crc32c(b, crc32c(a)) == crc32c(a ++ b). crc32c("123456789") == 0xE3069283.
std::uint32_t crc32c(std::span<const std::byte> bytes, std::uint32_t previous = 0);

// 64-bit FNV-1a, for short identifying hashes (the garment's patch-to-colour table).
// Not a checksum: it is only used to tell two tables apart.
std::uint64_t fnv1a64(std::span<const std::byte> bytes);

}  // namespace chromocap
