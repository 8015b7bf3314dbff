# Fuzzing (included from the top CMakeLists.txt). Three targets, each a LLVMFuzzerTestOneInput:
#   decode_fuzzer      any bytes through the decoding facade (Inspect, Decode, DecodePrefix)
#   round_trip_fuzzer  a small mesh built from the bytes, encoded, decoded and compared with Draco
#   gltf_fuzzer        any bytes as a .glb or .gltf through the glTF reader and the transcoder (--decode, and
#                      for small assets the IWAVELET_mesh_compression output), the result's invariants checked
# IWAVELET_BUILD_FUZZERS (clang only: CXX=clang++-14, in a build directory of its own; tools/fuzz.sh does
# it) builds them with libFuzzer, ASan and UBSan, and the codec's libraries with coverage and the same
# sanitizers. Independently, IWAVELET_BUILD_TESTS builds the same targets as fuzz_replay_* executables
# with the project's compiler and a main() that runs every file of the seed corpora and of the saved
# findings (ctest fuzz_replay_decode, fuzz_replay_round_trip, fuzz_replay_gltf; label fuzz), and the seed
# generator fuzz_make_seeds (not installed).
get_filename_component(IWAVELET_FUZZ_ROOT ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
set(IWAVELET_FUZZ_TARGETS decode round_trip gltf)
# The libraries each target links (the glTF one the transcoder's too).
set(IWAVELET_FUZZ_LIBS_decode iwavelet iwavelet_testdata)
set(IWAVELET_FUZZ_LIBS_round_trip iwavelet iwavelet_testdata)
set(IWAVELET_FUZZ_LIBS_gltf iwavelet_gltf iwavelet iwavelet_testdata)

if(IWAVELET_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "IWAVELET_BUILD_FUZZERS needs clang with libFuzzer (CXX=clang++-14), not "
                        "${CMAKE_CXX_COMPILER_ID}")
  endif()
  # UBSan stops at the first report (so that libFuzzer records it as a crash); frame pointers and debug
  # information for readable stacks.
  # IWAVELET_FUZZ_SANITIZERS empty: coverage alone, for throughput (the round trip runs about 13 x
  # faster than under ASan and UBSan: tools/fuzz.sh MINUTES round_trip --fast).
  set(IWAVELET_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the fuzzers (empty: none)")
  if(IWAVELET_FUZZ_SANITIZERS)
    set(IWAVELET_SANITIZE_FLAGS -fsanitize=${IWAVELET_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined
        -fno-omit-frame-pointer -g)
  else()
    set(IWAVELET_SANITIZE_FLAGS -fno-omit-frame-pointer -g)
  endif()
  foreach(lib iwavelet_decoding iwavelet iwavelet_testdata iwavelet_gltf)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${IWAVELET_SANITIZE_FLAGS})
  endforeach()
  foreach(target ${IWAVELET_FUZZ_TARGETS})
    add_executable(${target}_fuzzer ${target}_fuzzer.cc)
    target_include_directories(${target}_fuzzer PRIVATE ${IWAVELET_FUZZ_ROOT})
    target_link_libraries(${target}_fuzzer PRIVATE ${IWAVELET_FUZZ_LIBS_${target}})
    target_compile_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer ${IWAVELET_SANITIZE_FLAGS} ${IWAVELET_WARNINGS})
    target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer ${IWAVELET_SANITIZE_FLAGS})
  endforeach()
endif()

if(IWAVELET_BUILD_TESTS)
  foreach(target ${IWAVELET_FUZZ_TARGETS})
    add_executable(fuzz_replay_${target} replay_main.cc ${target}_fuzzer.cc)
    target_include_directories(fuzz_replay_${target} PRIVATE ${IWAVELET_FUZZ_ROOT})
    target_link_libraries(fuzz_replay_${target} PRIVATE ${IWAVELET_FUZZ_LIBS_${target}})
    target_compile_options(fuzz_replay_${target} PRIVATE ${IWAVELET_WARNINGS})
    if(IWAVELET_BUILD_FUZZERS)
      # The libraries carry coverage and sanitizer instrumentation then: link the sanitizers' runtimes.
      target_compile_options(fuzz_replay_${target} PRIVATE ${IWAVELET_SANITIZE_FLAGS})
      target_link_options(fuzz_replay_${target} PRIVATE ${IWAVELET_SANITIZE_FLAGS})
    endif()
    add_test(NAME fuzz_replay_${target}
             COMMAND fuzz_replay_${target} ${IWAVELET_FUZZ_ROOT}/testdata/fuzz/${target}
                     ${IWAVELET_FUZZ_ROOT}/testdata/fuzz/findings/${target})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  endforeach()
  add_executable(fuzz_make_seeds make_seeds.cc)
  target_include_directories(fuzz_make_seeds PRIVATE ${IWAVELET_FUZZ_ROOT})
  target_link_libraries(fuzz_make_seeds PRIVATE iwavelet_gltf iwavelet iwavelet_testdata)
  target_compile_options(fuzz_make_seeds PRIVATE ${IWAVELET_WARNINGS})
  if(IWAVELET_BUILD_FUZZERS)
    target_compile_options(fuzz_make_seeds PRIVATE ${IWAVELET_SANITIZE_FLAGS})
    target_link_options(fuzz_make_seeds PRIVATE ${IWAVELET_SANITIZE_FLAGS})
  endif()
endif()
