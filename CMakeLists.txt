cmake_minimum_required(VERSION 3.18)
project(draco_iwavelet VERSION 0.1.0 LANGUAGES CXX)

# Progressive, lossless-capable mesh codec on an irregular wavelet hierarchy, built on Draco 1.5.5.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IWAVELET_BUILD_TESTS "Build the GoogleTest suite" ON)
option(IWAVELET_BUILD_TOOLS "Build the command-line tools" ON)
option(IWAVELET_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)

include(third_party/dependencies.cmake)

set(IWAVELET_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# The error metric is the only user of CGAL; its compile flags (-frounding-math) stay in this one file.
add_library(iwavelet_metrics OBJECT src/draco_iwavelet/metrics/surface_distance.cc)
target_include_directories(iwavelet_metrics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(iwavelet_metrics PRIVATE iwavelet_third_party::draco iwavelet_third_party::cgal)
target_compile_options(iwavelet_metrics PRIVATE ${IWAVELET_WARNINGS})
set_target_properties(iwavelet_metrics PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(iwavelet
  src/draco_iwavelet/mesh/corner_table.cc
  src/draco_iwavelet/mesh/draco_conversion.cc
  src/draco_iwavelet/mesh/draco_cleanup.cc
  src/draco_iwavelet/hierarchy/subdivision_cases.cc
  src/draco_iwavelet/hierarchy/forward_subdivision.cc
  src/draco_iwavelet/hierarchy/level_parts.cc
  src/draco_iwavelet/hierarchy/inverse_subdivision.cc
  src/draco_iwavelet/hierarchy/hierarchy.cc
  src/draco_iwavelet/wavelet/quantization.cc
  src/draco_iwavelet/wavelet/lifting.cc
  src/draco_iwavelet/wavelet/lifting_reference.cc
  src/draco_iwavelet/codec/codec_shared.cc
  src/draco_iwavelet/codec/geometry_coder.cc
  src/draco_iwavelet/codec/encoder.cc
  src/draco_iwavelet/codec/decoder.cc
  $<TARGET_OBJECTS:iwavelet_metrics>
)
add_library(iwavelet::iwavelet ALIAS iwavelet)
target_include_directories(iwavelet PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include>)
# The encoder codes the two predictors on two threads.
find_package(Threads REQUIRED)
target_link_libraries(iwavelet PUBLIC iwavelet_third_party::draco Threads::Threads)
target_compile_options(iwavelet PRIVATE ${IWAVELET_WARNINGS})

# Mesh generators shared by tests, benchmarks and tools (icosphere, torus, genus-n, marching cubes).
add_library(iwavelet_testdata testdata/generators.cc testdata/draco_reference.cc)
target_include_directories(iwavelet_testdata PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(iwavelet_testdata PUBLIC iwavelet)
target_compile_options(iwavelet_testdata PRIVATE ${IWAVELET_WARNINGS})

if(IWAVELET_BUILD_TOOLS)
  add_executable(iwavelet_hierarchy tools/iwavelet_hierarchy.cc)
  target_link_libraries(iwavelet_hierarchy PRIVATE iwavelet iwavelet_testdata nlohmann_json::nlohmann_json)
  target_include_directories(iwavelet_hierarchy PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(iwavelet_hierarchy PRIVATE ${IWAVELET_WARNINGS})
  foreach(tool iwavelet_encoder iwavelet_decoder)
    add_executable(${tool} tools/${tool}.cc)
    target_include_directories(${tool} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${tool} PRIVATE iwavelet nlohmann_json::nlohmann_json)
    target_compile_options(${tool} PRIVATE ${IWAVELET_WARNINGS})
  endforeach()
  add_executable(iwavelet_compare tools/iwavelet_compare.cc tools/compare/comparison.cc tools/compare/report.cc
                                  tools/compare/svg_plot.cc)
  target_include_directories(iwavelet_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(iwavelet_compare PRIVATE iwavelet nlohmann_json::nlohmann_json)
  target_compile_options(iwavelet_compare PRIVATE ${IWAVELET_WARNINGS})
endif()

if(IWAVELET_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(iwavelet_tests
    src/draco_iwavelet/mesh/corner_table_test.cc
    src/draco_iwavelet/mesh/draco_conversion_test.cc
    src/draco_iwavelet/hierarchy/edge_set_test.cc
    src/draco_iwavelet/hierarchy/subdivision_cases_test.cc
    src/draco_iwavelet/hierarchy/level_parts_test.cc
    src/draco_iwavelet/hierarchy/inverse_subdivision_test.cc
    src/draco_iwavelet/hierarchy/hierarchy_test.cc
    src/draco_iwavelet/codec/codec_test.cc
    src/draco_iwavelet/codec/geometry_coder_test.cc
    src/draco_iwavelet/entropy/range_coder_test.cc
    src/draco_iwavelet/metrics/surface_distance_test.cc
    testdata/generators_test.cc
  )
  target_link_libraries(iwavelet_tests PRIVATE iwavelet iwavelet_testdata GTest::gtest_main)
  target_compile_options(iwavelet_tests PRIVATE ${IWAVELET_WARNINGS})
  target_compile_definitions(iwavelet_tests PRIVATE
    IWAVELET_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/corpus"
    IWAVELET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(iwavelet_tests DISCOVERY_TIMEOUT 60)
  # Large meshes in their own label (ctest -L large); CI runs them with the rest.
  add_executable(iwavelet_large_tests src/draco_iwavelet/codec/large_mesh_test.cc)
  target_link_libraries(iwavelet_large_tests PRIVATE iwavelet iwavelet_testdata GTest::gtest_main)
  target_compile_options(iwavelet_large_tests PRIVATE ${IWAVELET_WARNINGS})
  gtest_discover_tests(iwavelet_large_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS large TIMEOUT 600)
  if(IWAVELET_BUILD_TOOLS)
    add_test(NAME tool_iwavelet_hierarchy_json
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:iwavelet_hierarchy>
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tool_test
              -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_iwavelet_hierarchy.cmake)
    add_test(NAME tool_codec_round_trip
      COMMAND ${CMAKE_COMMAND} -DENCODER=$<TARGET_FILE:iwavelet_encoder> -DDECODER=$<TARGET_FILE:iwavelet_decoder>
              -DHIERARCHY=$<TARGET_FILE:iwavelet_hierarchy>
              -DMESH=${CMAKE_CURRENT_SOURCE_DIR}/testdata/blob.ply -DOUT=${CMAKE_CURRENT_BINARY_DIR}/codec_tool_test
              -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_codec_tools.cmake)
    # The comparison report on the bundled mesh, plus corpus meshes with normals, texture coordinates and
    # a generic attribute when the corpus is there: draco_encoder's sizes with --skip of those attributes
    # must equal the report's positions-only Draco sizes. (draco_encoder cannot skip the JOINTS, WEIGHTS and
    # MATERIAL attributes of fox.glb and CesiumMilkTruck.gltf, so those two are not comparable this way.)
    set(compare_meshes ${CMAKE_CURRENT_SOURCE_DIR}/testdata/blob.ply)
    foreach(m spot.obj spider.obj test_nm.obj featuretype.stl)
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../shared/corpus/${m})
        list(APPEND compare_meshes ${CMAKE_CURRENT_SOURCE_DIR}/../shared/corpus/${m})
      endif()
    endforeach()
    find_program(IWAVELET_DRACO_ENCODER draco_encoder)
    if(NOT IWAVELET_DRACO_ENCODER)
      set(IWAVELET_DRACO_ENCODER "")
    endif()
    string(REPLACE ";" "|" compare_meshes_arg "${compare_meshes}")
    add_test(NAME tool_iwavelet_compare
      COMMAND ${CMAKE_COMMAND} -DCOMPARE=$<TARGET_FILE:iwavelet_compare> "-DMESHES=${compare_meshes_arg}"
              -DDRACO_ENCODER=${IWAVELET_DRACO_ENCODER} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compare_test
              -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_iwavelet_compare.cmake)
  endif()
endif()

if(IWAVELET_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(iwavelet_bench bench/hierarchy_bench.cc)
  target_link_libraries(iwavelet_bench PRIVATE iwavelet iwavelet_testdata benchmark::benchmark_main)
  target_compile_options(iwavelet_bench PRIVATE ${IWAVELET_WARNINGS})
  add_executable(iwavelet_codec_table bench/codec_table.cc)
  target_link_libraries(iwavelet_codec_table PRIVATE iwavelet)
  target_include_directories(iwavelet_codec_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(iwavelet_codec_table PRIVATE ${IWAVELET_WARNINGS})
  target_compile_definitions(iwavelet_bench PRIVATE
    IWAVELET_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/corpus")
endif()
