# bench: Google Benchmark programs. The Hamming benchmark compares our scan against FAISS
# (IndexBinaryFlat) and OpenCV (BFMatcher, NORM_HAMMING); each peer is optional and the program
# says at start-up which ones it was built with.

# Full lookups for instruction counting (callgrind, qemu): core only, so cross builds have it.
add_executable(lookup_count lookup_count.cpp)
target_link_libraries(lookup_count PRIVATE chromocap::core chromocap::warnings)
# Tracker::track() over the frames tracker_frame wrote, for instructions per frame (qemu, callgrind).
add_executable(tracker_count tracker_count.cpp)
target_link_libraries(tracker_count PRIVATE chromocap::core chromocap::warnings)
if(CHROMOCAP_CORE_ONLY)
  return()
endif()

# §4.3 IK per frame: correspondences, Gauss-Newton, both, and the predicted render.
add_executable(ik_bench ik_bench.cpp)
target_link_libraries(ik_bench PRIVATE chromocap::core benchmark::benchmark chromocap::warnings)

# The per-frame colour stages (§5.3.1, §5.3.3, §5.3.5) against the former full-frame passes.
add_executable(colour_bench colour_bench.cpp)
target_link_libraries(colour_bench PRIVATE chromocap::core benchmark::benchmark chromocap::warnings)

# The full §4.2 lookup on a real database against brute force, stage by stage; and its memory.
add_executable(lookup_bench lookup_bench.cpp)
target_link_libraries(lookup_bench PRIVATE chromocap::core chromocap::platform benchmark::benchmark
  chromocap::warnings)
add_executable(lookup_memory lookup_memory.cpp)
target_link_libraries(lookup_memory PRIVATE chromocap::core chromocap::platform chromocap::warnings)

# The whole Tracker::track() per frame, stage by stage: median and p90 over the built-in
# sequences (simulated frames, any database); writes the frames for tracker_count.
add_executable(tracker_frame tracker_frame.cpp)
target_link_libraries(tracker_frame PRIVATE chromocap::session chromocap::tracker_options CLI11::CLI11 chromocap::warnings)

# §5.1 histogram localisation and the background model on a simulated frame.
add_executable(locate_bench locate_bench.cpp)
target_link_libraries(locate_bench PRIVATE chromocap::core chromocap::sim benchmark::benchmark chromocap::warnings)

# FAISS: Debian's libfaiss-dev ships a CMake package (static libfaiss.a needing OpenMP and BLAS);
# fall back to a plain library search for other layouts.
find_package(OpenMP QUIET COMPONENTS CXX)
find_package(faiss CONFIG QUIET)
if(TARGET faiss AND TARGET OpenMP::OpenMP_CXX)
  set(_bench_faiss faiss OpenMP::OpenMP_CXX)
else()
  find_path(FAISS_INCLUDE_DIR faiss/IndexBinaryFlat.h)
  find_library(FAISS_LIBRARY faiss)
  find_package(BLAS QUIET)
  find_package(LAPACK QUIET)
  if(FAISS_INCLUDE_DIR AND FAISS_LIBRARY AND TARGET OpenMP::OpenMP_CXX AND BLAS_FOUND
     AND LAPACK_FOUND)
    add_library(bench_faiss INTERFACE)
    target_include_directories(bench_faiss SYSTEM INTERFACE ${FAISS_INCLUDE_DIR})
    target_link_libraries(bench_faiss INTERFACE ${FAISS_LIBRARY} OpenMP::OpenMP_CXX
      ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES})
    set(_bench_faiss bench_faiss)
  endif()
endif()
if(_bench_faiss)
  message(STATUS "hamming_bench: FAISS peer enabled")
else()
  message(STATUS "hamming_bench: FAISS not found, benchmark runs without that peer")
endif()

find_package(OpenCV QUIET COMPONENTS core features2d)
if(OpenCV_FOUND)
  message(STATUS "hamming_bench: OpenCV ${OpenCV_VERSION} peer enabled")
else()
  message(STATUS "hamming_bench: OpenCV features2d not found, benchmark runs without that peer")
endif()

# Shared by the benchmark and the instruction-count driver.
add_library(bench_hamming_peers STATIC hamming_peers.cpp)
target_link_libraries(bench_hamming_peers PUBLIC chromocap::core PRIVATE chromocap::warnings)
if(_bench_faiss)
  target_link_libraries(bench_hamming_peers PRIVATE ${_bench_faiss})
  target_compile_definitions(bench_hamming_peers PRIVATE BENCH_HAVE_FAISS=1)
endif()
if(OpenCV_FOUND)
  target_include_directories(bench_hamming_peers SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(bench_hamming_peers PRIVATE ${OpenCV_LIBS})
  target_compile_definitions(bench_hamming_peers PRIVATE BENCH_HAVE_OPENCV=1)
endif()

add_executable(hamming_bench hamming_bench.cpp)
target_link_libraries(hamming_bench PRIVATE bench_hamming_peers benchmark::benchmark
  chromocap::warnings)

# Runs a fixed number of queries with one method, for valgrind --tool=callgrind (instructions per
# query) — see docs/bench-hamming.md.
add_executable(hamming_count hamming_count.cpp)
target_link_libraries(hamming_count PRIVATE bench_hamming_peers chromocap::warnings)

# Capture -> report latency of chromocapd's two-thread pipeline, paced at 30 and 60 fps.
if(TARGET chromocap_daemon)
  add_executable(latency_pipeline latency_pipeline.cpp)
  target_link_libraries(latency_pipeline PRIVATE chromocap_daemon CLI11::CLI11 chromocap::warnings)
endif()

# The two-camera body tracker per frame (ch. 6, §6.3): both 640x480 views, CPU time.
if(TARGET chromocap_body_eval)
  add_executable(body_frame body_frame.cpp)
  target_link_libraries(body_frame PRIVATE chromocap::body_eval chromocap::dbbuild chromocap::platform
    benchmark::benchmark chromocap::warnings)
  target_compile_definitions(body_frame PRIVATE CHROMOCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The same frame split by stage (BodyStage), median and p90: tracker_frame's peer.
  add_executable(body_stages body_stages.cpp)
  target_link_libraries(body_stages PRIVATE chromocap::body_eval chromocap::platform CLI11::CLI11
    chromocap::warnings)
  target_compile_definitions(body_stages PRIVATE CHROMOCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
