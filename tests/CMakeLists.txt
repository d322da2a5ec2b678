# Tests mirror the tree: tests/core/<module> for the portable core (also cross-built and run
# under qemu-user), tests/tools and tests/platform on the host, tests/vm for real kernel drivers.
add_subdirectory(support)
add_subdirectory(core)
if(NOT CHROMOCAP_CORE_ONLY)
  add_subdirectory(tools)
  add_subdirectory(platform)
  add_subdirectory(firmware)
  add_subdirectory(vm/e2e)
  add_subdirectory(vm/arm64)
endif()
