// Keeps a file mapping whose file is truncated underneath it from killing the process.
//
// A read of a mapped page that lies past the file's end raises SIGBUS, whose default action
// kills the process: `truncate -s 0 db.chromodb` (or a copy written in place) under a running
// chromocapd used to be an unhandled SIGBUS. Checking the size first does not help (the
// truncation can come between the check and the read), nor does MAP_POPULATE + mlock: the
// kernel zaps every page past the new end on truncation, locked or copied-on-write ones too.
//
// So: a process-wide SIGBUS handler that, when the faulting address lies in a guarded mapping,
// maps anonymous zero pages over that whole mapping (MAP_FIXED, same address and size), marks
// it faulted and returns; the faulting read is retried and reads zeros. Zeros are memory-safe
// for every reader of a validated database (DatabaseView's accessors clamp offsets), and the
// owner sees faulted() and refuses the data (MappedFile::check). A SIGBUS anywhere else goes to
// the handler installed before (or the default action: the process dies as it would have).
#pragma once

#include <cstddef>

namespace chromocap::platform::detail {

inline constexpr int kMaxGuardedMappings = 64;

// Guards [begin, begin + size). Returns the slot, or -1 when all kMaxGuardedMappings slots are
// taken (the mapping is then unguarded, as before). Installs the handler on first use.
int guardMapping(const void* begin, std::size_t size);
// Before munmap: the slot no longer catches faults.
void unguardMapping(int slot);
// Whether a read past the file's end hit this mapping (it now reads zeros).
bool mappingFaulted(int slot);

}  // namespace chromocap::platform::detail
