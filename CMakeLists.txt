cmake_minimum_required(VERSION 3.18)
project(draco_iwavelet VERSION 0.1.0 LANGUAGES CXX)

# Progressive, lossless-capable mesh codec on an irregular wavelet hierarchy, built on Draco 1.5.5.

# A parent project (add_subdirectory) keeps its own build type and standard settings; standing alone,
# the project builds Release by default (FORCE: project() has already put an empty CMAKE_BUILD_TYPE in
# the cache, which a set(CACHE) without it leaves empty).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(IWAVELET_TOP_LEVEL ON)
else()
  set(IWAVELET_TOP_LEVEL OFF)
endif()
if(IWAVELET_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IWAVELET_BUILD_TESTS "Build the GoogleTest suite" ${IWAVELET_TOP_LEVEL})
option(IWAVELET_BUILD_TOOLS "Build the command-line tools" ${IWAVELET_TOP_LEVEL})
option(IWAVELET_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${IWAVELET_TOP_LEVEL})
option(IWAVELET_BUILD_FUZZERS "Build the libFuzzer targets (needs clang: CXX=clang++)" OFF)
option(IWAVELET_INSTALL "Generate the install target" ${IWAVELET_TOP_LEVEL})

include(GNUInstallDirs)
include(third_party/dependencies.cmake)

set(IWAVELET_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

# The decoder alone: a program that only reads streams links this (draco_iwavelet::decoder) and none of
# the encoder's objects (the inverse subdivision, the hierarchy, the clean-up).
add_library(iwavelet_decoding
  src/draco_iwavelet/bitstream/checksum.cc
  src/draco_iwavelet/bitstream/format.cc
  src/draco_iwavelet/bitstream/header.cc
  src/draco_iwavelet/bitstream/layout.cc
  src/draco_iwavelet/attributes/attribute_quantization.cc
  src/draco_iwavelet/attributes/attribute_coder.cc
  src/draco_iwavelet/mesh/corner_table.cc
  src/draco_iwavelet/mesh/draco_conversion.cc
  src/draco_iwavelet/hierarchy/subdivision_cases.cc
  src/draco_iwavelet/hierarchy/forward_subdivision.cc
  src/draco_iwavelet/wavelet/quantization.cc
  src/draco_iwavelet/wavelet/lifting.cc
  src/draco_iwavelet/codec/connectivity_decoder.cc
  src/draco_iwavelet/codec/reversed_faces.cc
  src/draco_iwavelet/entropy/geometry_coder.cc
  src/draco_iwavelet/codec/level_stages_decoder.cc
  src/draco_iwavelet/codec/decoder.cc
  src/draco_iwavelet/iwavelet_decode.cc
)
# The whole codec (draco_iwavelet::iwavelet): the encoder on top of the decoder.
add_library(iwavelet
  src/draco_iwavelet/mesh/corner_matching.cc
  src/draco_iwavelet/mesh/draco_cleanup.cc
  src/draco_iwavelet/mesh/face_orientation.cc
  src/draco_iwavelet/mesh/input_check.cc
  src/draco_iwavelet/hierarchy/level_parts.cc
  src/draco_iwavelet/hierarchy/inverse_subdivision.cc
  src/draco_iwavelet/hierarchy/hierarchy.cc
  src/draco_iwavelet/codec/connectivity_encoder.cc
  src/draco_iwavelet/codec/attribute_encoder.cc
  src/draco_iwavelet/codec/base_encoder.cc
  src/draco_iwavelet/codec/coarse_level_search.cc
  src/draco_iwavelet/codec/level_stages_encoder.cc
  src/draco_iwavelet/codec/encoder.cc
  src/draco_iwavelet/iwavelet_encode.cc
  src/draco_iwavelet/iwavelet_analysis.cc
)
# The encoder codes the two predictors on threads of their own; the corner table (in the decoder too)
# builds large tables on several.
find_package(Threads REQUIRED)
target_link_libraries(iwavelet_decoding PUBLIC iwavelet_third_party::draco PRIVATE Threads::Threads)
target_link_libraries(iwavelet PUBLIC iwavelet_decoding iwavelet_third_party::draco PRIVATE Threads::Threads)
foreach(lib iwavelet_decoding iwavelet)
  target_include_directories(${lib} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${lib} PRIVATE ${IWAVELET_WARNINGS})
  target_compile_features(${lib} PUBLIC cxx_std_17)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_EXTENSIONS OFF)
endforeach()
set_target_properties(iwavelet_decoding PROPERTIES EXPORT_NAME decoder OUTPUT_NAME draco_iwavelet_decoder)
set_target_properties(iwavelet PROPERTIES EXPORT_NAME iwavelet OUTPUT_NAME draco_iwavelet)
add_library(draco_iwavelet::iwavelet ALIAS iwavelet)
add_library(draco_iwavelet::decoder ALIAS iwavelet_decoding)

# The error metric of the comparison tool, the tests and the benchmarks: the only user of CGAL, whose
# compile flags (-frounding-math) stay in this one library; not part of the codec.
if(IWAVELET_BUILD_TOOLS OR IWAVELET_BUILD_TESTS OR IWAVELET_BUILD_BENCHMARKS)
  include(third_party/tool_dependencies.cmake)
  add_library(iwavelet_metrics STATIC src/draco_iwavelet/metrics/surface_distance.cc)
  target_include_directories(iwavelet_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(iwavelet_metrics PUBLIC iwavelet_third_party::draco PRIVATE iwavelet_third_party::cgal)
  target_compile_options(iwavelet_metrics PRIVATE ${IWAVELET_WARNINGS})
endif()

# Mesh generators shared by tests, benchmarks and tools (icosphere, torus, genus-n, marching cubes).
if(IWAVELET_BUILD_TOOLS OR IWAVELET_BUILD_TESTS OR IWAVELET_BUILD_BENCHMARKS OR IWAVELET_BUILD_FUZZERS)
add_library(iwavelet_testdata STATIC testdata/generators.cc testdata/draco_reference.cc testdata/attribute_meshes.cc
            src/draco_iwavelet/wavelet/lifting_reference.cc)
target_include_directories(iwavelet_testdata PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(iwavelet_testdata PUBLIC iwavelet)
target_compile_options(iwavelet_testdata PRIVATE ${IWAVELET_WARNINGS})
endif()

# glTF assets (src/draco_iwavelet/gltf): the IWAVELET_mesh_compression extension, the transcoder, with the
# project's private tinygltf (third_party/tinygltf: Debian's header compiled here under another namespace,
# since libdraco exports a clashing copy of its own).
if(IWAVELET_BUILD_TOOLS OR IWAVELET_BUILD_TESTS OR IWAVELET_BUILD_FUZZERS)
  find_package(nlohmann_json 3 REQUIRED)
  add_library(iwavelet_gltf STATIC
    third_party/tinygltf/tinygltf_private.cc
    src/draco_iwavelet/gltf/gltf_asset.cc
    src/draco_iwavelet/gltf/primitive_mesh.cc
    src/draco_iwavelet/gltf/wavelet_extension.cc
    src/draco_iwavelet/gltf/transcoder.cc
  )
  target_include_directories(iwavelet_gltf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(iwavelet_gltf PUBLIC iwavelet nlohmann_json::nlohmann_json)
  target_compile_options(iwavelet_gltf PRIVATE ${IWAVELET_WARNINGS})
  # tinygltf's own code is not held to the project's warnings.
  set_source_files_properties(third_party/tinygltf/tinygltf_private.cc PROPERTIES COMPILE_OPTIONS "-w")
  set_target_properties(iwavelet_gltf PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_EXTENSIONS OFF)
endif()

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
  add_executable(iwavelet_transcoder tools/iwavelet_transcoder.cc)
  target_include_directories(iwavelet_transcoder PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(iwavelet_transcoder PRIVATE iwavelet_gltf nlohmann_json::nlohmann_json)
  target_compile_options(iwavelet_transcoder PRIVATE ${IWAVELET_WARNINGS})
  add_executable(iwavelet_compare tools/iwavelet_compare.cc tools/compare/comparison.cc tools/compare/report.cc
                                  tools/compare/svg_plot.cc tools/compare/attribute_error.cc
                                  tools/compare/lod_anchor.cc)
  target_include_directories(iwavelet_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(iwavelet_compare PRIVATE iwavelet iwavelet_metrics iwavelet_testdata
                        iwavelet_third_party::meshoptimizer nlohmann_json::nlohmann_json)
  target_compile_options(iwavelet_compare PRIVATE ${IWAVELET_WARNINGS})
endif()

if(IWAVELET_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(iwavelet_tests
    src/draco_iwavelet/mesh/corner_table_test.cc
    src/draco_iwavelet/mesh/draco_conversion_test.cc
    src/draco_iwavelet/mesh/face_orientation_test.cc
    src/draco_iwavelet/mesh/input_check_test.cc
    src/draco_iwavelet/hierarchy/edge_set_test.cc
    src/draco_iwavelet/hierarchy/subdivision_cases_test.cc
    src/draco_iwavelet/hierarchy/level_parts_test.cc
    src/draco_iwavelet/hierarchy/inverse_subdivision_test.cc
    src/draco_iwavelet/hierarchy/hierarchy_test.cc
    src/draco_iwavelet/codec/codec_test.cc
    src/draco_iwavelet/codec/attribute_test.cc
    src/draco_iwavelet/attributes/attribute_coder_test.cc
    src/draco_iwavelet/iwavelet_test.cc
    src/draco_iwavelet/entropy/connectivity_models_test.cc
    src/draco_iwavelet/entropy/geometry_coder_test.cc
    src/draco_iwavelet/entropy/range_coder_test.cc
    src/draco_iwavelet/metrics/surface_distance_test.cc
    testdata/generators_test.cc
    # iwavelet_compare's attribute measurements
    tools/compare/comparison_test.cc
    tools/compare/comparison.cc
    tools/compare/attribute_error.cc
    # iwavelet_compare's anchor: meshoptimizer's LODs coded by Draco
    tools/compare/lod_anchor_test.cc
    tools/compare/lod_anchor.cc
  )
  target_link_libraries(iwavelet_tests PRIVATE iwavelet iwavelet_testdata iwavelet_metrics
                        iwavelet_third_party::meshoptimizer GTest::gtest_main)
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
  # The glTF transcoder (src/draco_iwavelet/gltf) in process, on generated assets (testdata/gltf_assets.h)
  # and the corpus' glTF assets (skipped when the corpus is missing); Draco's glTF reader on the outputs.
  add_executable(iwavelet_gltf_tests src/draco_iwavelet/gltf/transcoder_test.cc testdata/gltf_assets.cc)
  target_include_directories(iwavelet_gltf_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(iwavelet_gltf_tests PRIVATE iwavelet_gltf iwavelet_testdata GTest::gtest_main)
  target_compile_options(iwavelet_gltf_tests PRIVATE ${IWAVELET_WARNINGS})
  target_compile_definitions(iwavelet_gltf_tests PRIVATE
    IWAVELET_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/corpus"
    IWAVELET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(iwavelet_gltf_tests DISCOVERY_TIMEOUT 60)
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
    # Bad input (face indices outside the vertices, a range that overflows a float, counts beyond the file, a
    # directory, a FIFO): exit status 1 with a message naming the file, quickly, and no output.
    add_test(NAME tool_bad_input
      COMMAND ${CMAKE_COMMAND} -DENCODER=$<TARGET_FILE:iwavelet_encoder> -DDECODER=$<TARGET_FILE:iwavelet_decoder>
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad_input_test
              -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_bad_input.cmake)
    # The comparison report on the bundled mesh, plus corpus meshes with normals, texture coordinates and
    # a generic attribute when the corpus is there: draco_encoder's sizes with --skip of those attributes
    # must equal the report's positions-only Draco sizes, and without --skip its Draco sizes with the
    # attributes; both codecs must report bytes for every attribute. (draco_encoder cannot skip the JOINTS,
    # WEIGHTS and MATERIAL attributes of fox.glb and CesiumMilkTruck.gltf, so those two are not comparable
    # this way.)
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
    # iwavelet_transcoder in every mode on the bundled generated asset and the corpus' glTF assets (those
    # there when the test runs), every output through tools/gltf_check (Khronos' validator and a load with
    # Draco decoding; Node.js and the checker's npm packages are required: tools/setup.sh), and bad usage.
    find_program(IWAVELET_NODE node)
    if(NOT IWAVELET_NODE)
      set(IWAVELET_NODE "")
    endif()
    set(transcoder_corpus_assets gltf/Box.glb gltf/Triangle/Triangle.gltf gltf/CesiumMan.glb gltf/SheenCloth.glb
        gltf/MultiUVTest/MultiUVTest.gltf gltf/VertexColorTest/VertexColorTest.gltf
        gltf/TwoSidedPlane/TwoSidedPlane.gltf gltf/DuplicateMeshes/duplicate_meshes.gltf
        gltf/SpheresScaledInstances/spheres_scaled_instances.gltf gltf/AnimatedMorphCube/AnimatedMorphCube.gltf
        gltf/SimpleSparseAccessor/SimpleSparseAccessor.gltf fox.glb CesiumMilkTruck/CesiumMilkTruck.gltf)
    string(REPLACE ";" "|" transcoder_corpus_arg "${transcoder_corpus_assets}")
    add_test(NAME tool_iwavelet_transcoder
      COMMAND ${CMAKE_COMMAND} -DTRANSCODER=$<TARGET_FILE:iwavelet_transcoder> -DNODE=${IWAVELET_NODE}
              -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/tools/gltf_check/check_gltf.mjs
              -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/testdata/gltf/mixed_primitives.glb
              -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/../shared/corpus "-DCORPUS_ASSETS=${transcoder_corpus_arg}"
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/transcoder_test
              -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_iwavelet_transcoder.cmake)
  endif()
  # The installed package from outside: a fresh build of this project (no tests, tools or benchmarks)
  # installed into a temporary prefix, tests/consumer built against it with find_package and with
  # pkg-config, both consumers run.
  add_test(NAME install_consumer
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer_test -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}
            "-DGENERATOR=${CMAKE_GENERATOR}"
            -DCXX=${CMAKE_CXX_COMPILER} -DNM=${CMAKE_NM}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_install_consumer.cmake)
  set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 900 PROCESSORS 2)
endif()
add_subdirectory(fuzz)

if(IWAVELET_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(iwavelet_bench bench/hierarchy_bench.cc)
  target_link_libraries(iwavelet_bench PRIVATE iwavelet iwavelet_testdata iwavelet_metrics benchmark::benchmark_main)
  target_compile_options(iwavelet_bench PRIVATE ${IWAVELET_WARNINGS})
  add_executable(iwavelet_codec_table bench/codec_table.cc)
  target_link_libraries(iwavelet_codec_table PRIVATE iwavelet)
  target_include_directories(iwavelet_codec_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(iwavelet_codec_table PRIVATE ${IWAVELET_WARNINGS})
  target_compile_definitions(iwavelet_bench PRIVATE
    IWAVELET_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/corpus")
endif()

# Install and export: headers (the facade and what it includes), both libraries, the CMake package
# (find_package(draco_iwavelet CONFIG): draco_iwavelet::iwavelet, draco_iwavelet::decoder) and a
# pkg-config file (draco_iwavelet.pc, draco_iwavelet_decoder.pc).
if(IWAVELET_INSTALL)
  include(CMakePackageConfigHelpers)
  set(IWAVELET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/draco_iwavelet)
  install(FILES src/draco_iwavelet/iwavelet.h src/draco_iwavelet/iwavelet_analysis.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/draco_iwavelet)
  install(FILES src/draco_iwavelet/bitstream/stream_error.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/draco_iwavelet/bitstream)
  install(TARGETS iwavelet iwavelet_decoding iwavelet_third_party_draco EXPORT draco_iwavelet_targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT draco_iwavelet_targets NAMESPACE draco_iwavelet:: DESTINATION ${IWAVELET_CMAKE_DIR}
          FILE draco_iwavelet_targets.cmake)
  configure_package_config_file(cmake/draco_iwavelet-config.cmake.in
                                ${CMAKE_CURRENT_BINARY_DIR}/draco_iwavelet-config.cmake
                                INSTALL_DESTINATION ${IWAVELET_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/draco_iwavelet-config-version.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/draco_iwavelet-config.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/draco_iwavelet-config-version.cmake
          DESTINATION ${IWAVELET_CMAKE_DIR})
  # The .pc files name the prefix installed to, which cmake --install --prefix can change after the
  # configuration: they are written at install time.
  install(CODE "set(IWAVELET_PC_IN \"${CMAKE_CURRENT_SOURCE_DIR}/cmake\")
    set(IWAVELET_PC_OUT \"${CMAKE_CURRENT_BINARY_DIR}\")
    set(PROJECT_VERSION \"${PROJECT_VERSION}\")
    set(IWAVELET_PC_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
    set(IWAVELET_PC_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")")
  install(CODE [[
    foreach(dir LIBDIR INCLUDEDIR)
      if(NOT IS_ABSOLUTE "${IWAVELET_PC_${dir}}")
        set(IWAVELET_PC_${dir} "\${prefix}/${IWAVELET_PC_${dir}}")
      endif()
    endforeach()
    foreach(pc draco_iwavelet draco_iwavelet_decoder)
      configure_file("${IWAVELET_PC_IN}/${pc}.pc.in" "${IWAVELET_PC_OUT}/${pc}.pc" @ONLY)
    endforeach()
  ]])
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/draco_iwavelet.pc ${CMAKE_CURRENT_BINARY_DIR}/draco_iwavelet_decoder.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  if(IWAVELET_BUILD_TOOLS)
    install(TARGETS iwavelet_encoder iwavelet_decoder RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()
