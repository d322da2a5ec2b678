#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test — host (unit,
# end-to-end, real-kernel-driver VM tests, the arm64 appliance booted under qemu-system-aarch64),
# each libFuzzer target briefly, and the core cross-built for aarch64 and armhf under qemu-user.
# Works from a clone anywhere (under /tmp, /root, in a path with spaces). Exits non-zero if
# anything fails.
set -euo pipefail
cd "$(dirname "$0")"
tools/install-deps.sh
jobs=$(nproc)

echo "== host: configure, build, test"
cmake --preset host-relwithdebinfo >/dev/null
cmake --build --preset host-relwithdebinfo -j "$jobs"
# The arm64 .debs that the arm64 appliance VM test (vm_arm64_appliance) boots.
echo "== arm64 packages (deb-arm64 preset): cross-build, cpack"
tests/vm/arm64/build-debs.sh
# The armhf packages (tests/vm/arm64/build-debs.sh armhf) are not built here: ~20 min cold on
# the shared 2 cores and nothing boots them; docs/RESULTS.md "armhf packages".
ctest --preset host-relwithdebinfo -j "$jobs"

# ASan + UBSan (host-asan: -O1 -g1, assertions on, -fno-sanitize-recover=all) over every host
# test that does not boot a VM (label vm): the unit tests of core, platform, output, firmware and
# tools, chromocapd's service and fault tests, and the end-to-end tests with the fixtures that
# build their databases through the CLI. LeakSanitizer's suppressions (third-party caches only)
# are tests/sanitizers/lsan.supp. Left out, because ASan changes what it measures, not because of
# a report: chromocapd_soak_short checks that RSS grows by at most 2 MiB, and ASan's quarantine
# of freed memory grows RSS by design. Cost, cold and warm: docs/RESULTS.md "Sanitizers".
echo "== host-asan: build and run every non-VM host test under ASan + UBSan"
cmake --preset host-asan >/dev/null
cmake --build --preset host-asan -j "$jobs"
ctest --preset host-asan -j "$jobs" -LE vm -E '^chromocapd_soak_short$'

# Every parser of outside data under libFuzzer, a few seconds each on its checked-in corpus
# (fuzz/; the long campaign is tools/fuzz/run-fuzzers.sh).
echo "== fuzz (clang, libFuzzer + ASan + UBSan): build, run each target briefly"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs"
ctest --preset fuzz

for arch in aarch64 armhf; do
  echo "== $arch (qemu-user): configure, build, test"
  cmake --preset "$arch" >/dev/null
  cmake --build --preset "$arch" -j "$jobs"
  ctest --preset "$arch" -j "$jobs"
done
echo "chromocap: all test suites passed"
