# Third-party libraries, found once. Optional ones set CHROMOCAP_HAVE_<X>, which lands in
# the generated config header (cmake/config.h.in) and decides which backends are compiled.

# Eigen is header-only; in a cross build the host's headers serve every target.
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  add_library(Eigen3::Eigen INTERFACE IMPORTED)
  set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${EIGEN3_INCLUDE_DIR})
endif()

find_package(Threads REQUIRED)

if(CHROMOCAP_BUILD_TESTS)
  if(CHROMOCAP_GTEST_FROM_SOURCE)
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
    # googletest 1.12 defines the GTest:: aliases itself.
  else()
    find_package(GTest REQUIRED)
  endif()
endif()

if(NOT CHROMOCAP_CORE_ONLY)
  find_package(PkgConfig REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(PNG REQUIRED)
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs videoio calib3d)
  set(CHROMOCAP_HAVE_OPENCV ${OpenCV_FOUND})
  if(CHROMOCAP_BUILD_BENCH)
    find_package(benchmark REQUIRED)
  endif()
endif()

# Outputs (platform/output, tools/hostclient): the USB gadget needs libusbgx (Debian
# libusbgx-dev, which also needs libconfig-dev), the host client libusb-1.0.
if(NOT CHROMOCAP_CORE_ONLY)
  pkg_check_modules(LIBUSBGX QUIET IMPORTED_TARGET libusbgx)
  set(CHROMOCAP_HAVE_LIBUSBGX ${LIBUSBGX_FOUND})
  pkg_check_modules(LIBUSB QUIET IMPORTED_TARGET libusb-1.0)
  set(CHROMOCAP_HAVE_LIBUSB ${LIBUSB_FOUND})
endif()

# Capture backends (platform/capture): libjpeg-turbo decodes MJPEG, libcamera is the second
# camera stack, zlib compresses recordings. Absent optional ones leave their backend out.
if(NOT CHROMOCAP_CORE_ONLY)
  option(CHROMOCAP_WITH_LIBCAMERA "Build the libcamera capture backend when libcamera is found" ON)
  pkg_check_modules(TURBOJPEG QUIET IMPORTED_TARGET libturbojpeg)
  set(CHROMOCAP_HAVE_LIBJPEG ${TURBOJPEG_FOUND})
  if(CHROMOCAP_WITH_LIBCAMERA)
    pkg_check_modules(LIBCAMERA QUIET IMPORTED_TARGET libcamera)
    set(CHROMOCAP_HAVE_LIBCAMERA ${LIBCAMERA_FOUND})
  endif()
  find_package(ZLIB REQUIRED)
endif()

# Printable garment patterns (tools/garment): cairo's PDF and SVG surfaces (Debian libcairo2-dev).
if(NOT CHROMOCAP_CORE_ONLY)
  pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo cairo-pdf cairo-svg)
  set(CHROMOCAP_HAVE_CAIRO ${CAIRO_FOUND})
endif()
