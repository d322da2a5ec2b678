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

# ASan + UBSan (Debug) over a subset: the recording, appliance-config and pipeline tests. Not
# the whole suite (its cold build does not fit the CI budget on 2 cores) and not
# chromocapd_service_test (timing-bound: ~1 fps under ASan). docs/RESULTS.md "Sanitizers".
echo "== host-asan: build and run the recording, config and pipeline tests"
cmake --preset host-asan >/dev/null
cmake --build --preset host-asan -j "$jobs" --target appliance_config_test firmware_pipeline_parts_test capture_recording_test capture_recording_fault_test
ctest --preset host-asan -j "$jobs" -R '^(appliance_config_test|firmware_pipeline_parts_test|capture_recording_test|capture_recording_fault_test)$'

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
