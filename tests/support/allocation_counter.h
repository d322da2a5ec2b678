// Counts the heap allocations of a test executable, so a test can prove that a per-frame call
// allocates nothing (house rule: allocate at start-up, reuse). Linking the
// chromocap_allocation_counter library replaces the global operator new and delete of that
// executable with counting versions over malloc/free.
#pragma once

namespace chromocap::testing {

// Calls of any form of operator new so far, in every thread.
long allocationCount();

}  // namespace chromocap::testing
