# ctest install_consumer: the installed package, used from outside the build tree.
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch dir> [-DBUILD_DIR=<built tree>] [-DGENERATOR=<generator>]
#         [-DCXX=<c++ compiler>]
#         [-DNM=<nm>] -P tests/test_install_consumer.cmake
# 1. configures a fresh build of the project (tests, tools and benchmarks off) in WORK_DIR/build (it must
#    default to Release), and installs with cmake --install --prefix WORK_DIR/prefix the build tree
#    BUILD_DIR when given (ctest's own, built already), else that fresh one, built first (2 jobs);
# 2. checks the installed files: the facade's headers, both static libraries, the CMake package, the .pc
#    files; the exported targets link Draco only; the decoder library holds none of the encoder's objects;
# 3. configures and builds tests/consumer with CMAKE_PREFIX_PATH=WORK_DIR/prefix (and checks that it found
#    the package there), runs iwavelet_consumer (encode, decode, compare with Draco) and
#    iwavelet_decoder_consumer (draco_iwavelet::decoder alone) on the stream the first one writes;
# 4. compiles and links both consumers by hand with pkg-config --cflags --libs (skipped, with a message,
#    when pkg-config is missing) and runs them.
cmake_minimum_required(VERSION 3.18)

foreach(var SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "install_consumer: -D${var}= is required")
  endif()
endforeach()
set(build ${WORK_DIR}/build)
set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer)
set(pc_build ${WORK_DIR}/pkg-config)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR} ${pc_build})

set(generator_args)
if(GENERATOR)
  set(generator_args -G ${GENERATOR})
endif()
set(compiler_args)
if(CXX)
  set(compiler_args -DCMAKE_CXX_COMPILER=${CXX})
endif()

# Runs a command; on failure prints its output and stops.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install_consumer: ${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  string(STRIP "${out}" out)
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

string(TIMESTAMP start "%s")

# 1. The project standing alone defaults to Release (configured only); then installed, from BUILD_DIR when
#    given (the tree ctest runs in, already built: no second build of the libraries), else from a fresh
#    build of the libraries alone.
run("configuring the project"
    ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} ${generator_args} ${compiler_args}
    -DIWAVELET_BUILD_TESTS=OFF -DIWAVELET_BUILD_TOOLS=OFF -DIWAVELET_BUILD_BENCHMARKS=OFF -DIWAVELET_BUILD_FUZZERS=OFF)
file(STRINGS ${build}/CMakeCache.txt build_type REGEX "^CMAKE_(BUILD_TYPE|CONFIGURATION_TYPES):")
if(NOT build_type MATCHES "CMAKE_BUILD_TYPE:STRING=Release|CMAKE_CONFIGURATION_TYPES:")
  message(FATAL_ERROR "install_consumer: the project standing alone does not default to Release: ${build_type}")
endif()
if(BUILD_DIR)
  set(build ${BUILD_DIR})
else()
  run("building the project" ${CMAKE_COMMAND} --build ${build} --config Release --parallel 2)
endif()
run("installing the project" ${CMAKE_COMMAND} --install ${build} --config Release --prefix ${prefix})
string(TIMESTAMP built "%s")

# 2. What is installed.
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
list(SORT installed)
string(REPLACE ";" "\n  " installed_list "${installed}")
message(STATUS "install_consumer: installed into ${prefix}:\n  ${installed_list}")
foreach(f include/draco_iwavelet/iwavelet.h include/draco_iwavelet/bitstream/stream_error.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install_consumer: ${f} is not installed")
  endif()
endforeach()
foreach(name libdraco_iwavelet.a libdraco_iwavelet_decoder.a draco_iwavelet-config.cmake
             draco_iwavelet-config-version.cmake draco_iwavelet_targets.cmake draco_iwavelet.pc
             draco_iwavelet_decoder.pc)
  file(GLOB_RECURSE found ${prefix}/${name})
  if(NOT found)
    message(FATAL_ERROR "install_consumer: ${name} is not installed")
  endif()
  list(GET found 0 found)
  string(MAKE_C_IDENTIFIER ${name} key)
  set(path_${key} ${found})
endforeach()
# Every header the installed facade includes from draco_iwavelet/ is installed.
foreach(header ${installed})
  if(header MATCHES "^include/.*\\.h$")
    file(STRINGS ${prefix}/${header} includes REGEX "^#include \"draco_iwavelet/")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
      if(NOT EXISTS ${prefix}/include/${included})
        message(FATAL_ERROR "install_consumer: ${header} includes ${included}, which is not installed")
      endif()
    endforeach()
  endif()
endforeach()
# The codec links Draco (and Eigen's headers, Threads) only: none of the tools', tests' or benchmarks'
# dependencies, and no path into the source or build tree.
file(READ ${path_draco_iwavelet_targets_cmake} targets)
foreach(bad CGAL nlohmann tinygltf benchmark GTest gtest iwavelet_metrics iwavelet_testdata ${SOURCE_DIR} ${build})
  string(FIND "${targets}" "${bad}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "install_consumer: the exported targets name ${bad}:\n${targets}")
  endif()
endforeach()
# The decoder library holds none of the encoder's objects.
if(NOT NM)
  find_program(NM nm)
endif()
if(NM)
  run("nm of the decoder library" ${NM} -C ${path_libdraco_iwavelet_decoder_a})
  foreach(bad "inverse_subdivision" "hierarchy\\.cc\\.o" "draco_cleanup" "connectivity_encoder" "iwavelet_encode"
              "[TW] draco_iwavelet::BuildHierarchy" "[TW] draco_iwavelet::CleanUpAsDraco"
              "[TW] draco_iwavelet::InverseSubdivide" "[TW] draco_iwavelet::Encoder::")
    if(run_output MATCHES "${bad}")
      message(FATAL_ERROR "install_consumer: libdraco_iwavelet_decoder.a has the encoder's ${bad}")
    endif()
  endforeach()
  # ... which the whole library has (so that the check above looks for names that exist).
  run("nm of the library" ${NM} -C ${path_libdraco_iwavelet_a})
  foreach(good "T draco_iwavelet::BuildHierarchy" "T draco_iwavelet::CleanUpAsDraco"
               "T draco_iwavelet::Encoder::EncodeMeshToBuffer")
    if(NOT run_output MATCHES "${good}")
      message(FATAL_ERROR "install_consumer: libdraco_iwavelet.a has no ${good}: the decoder check is stale")
    endif()
  endforeach()
else()
  message(STATUS "install_consumer: no nm: the decoder library's symbols are not checked")
endif()

# 3. The consumer project, with find_package.
run("configuring tests/consumer"
    ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${consumer_build} ${generator_args} ${compiler_args}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${consumer_build}/CMakeCache.txt package_dir REGEX "^draco_iwavelet_DIR:")
string(FIND "${package_dir}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "install_consumer: tests/consumer found draco_iwavelet elsewhere: ${package_dir}")
endif()
run("building tests/consumer" ${CMAKE_COMMAND} --build ${consumer_build} --config Release --parallel 2)
foreach(program consumer decoder_consumer)
  set(${program} "")
  foreach(dir ${consumer_build} ${consumer_build}/Release)  # single- and multi-configuration generators
    if(NOT ${program} AND EXISTS ${dir}/iwavelet_${program}${CMAKE_EXECUTABLE_SUFFIX})
      set(${program} ${dir}/iwavelet_${program}${CMAKE_EXECUTABLE_SUFFIX})
    endif()
  endforeach()
  if(NOT ${program})
    message(FATAL_ERROR "install_consumer: tests/consumer built no iwavelet_${program}")
  endif()
endforeach()
run("iwavelet_consumer" ${consumer} ${WORK_DIR}/icosphere.iwvl)
message(STATUS "${run_output}")
run("iwavelet_decoder_consumer" ${decoder_consumer} ${WORK_DIR}/icosphere.iwvl 320)
message(STATUS "${run_output}")
# The decoder consumer has none of the encoder's code.
if(NM)
  run("nm of iwavelet_decoder_consumer" ${NM} -C ${decoder_consumer})
  if(run_output MATCHES "draco_iwavelet::(BuildHierarchy|CleanUpAsDraco|InverseSubdivide|Encoder::)")
    message(FATAL_ERROR "install_consumer: iwavelet_decoder_consumer has the encoder's ${CMAKE_MATCH_1}")
  endif()
endif()

# 4. The same two programs compiled by hand with pkg-config's flags.
find_program(PKG_CONFIG pkg-config)
if(NOT PKG_CONFIG)
  message(STATUS "install_consumer: no pkg-config: the .pc files are not checked")
else()
  if(NOT CXX)
    find_program(CXX NAMES c++ g++ clang++)
  endif()
  get_filename_component(pc_dir ${path_draco_iwavelet_pc} DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
  foreach(pair "draco_iwavelet:main.cc:iwavelet_consumer"
               "draco_iwavelet_decoder:decode_main.cc:iwavelet_decoder_consumer")
    string(REPLACE ":" ";" pair "${pair}")
    list(GET pair 0 package)
    list(GET pair 1 source)
    list(GET pair 2 program)
    run("pkg-config --cflags --libs ${package}" ${PKG_CONFIG} --cflags --libs ${package})
    string(STRIP "${run_output}" flags)
    string(FIND "${flags}" "${prefix}/" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "install_consumer: pkg-config --cflags --libs ${package} does not name ${prefix}: ${flags}")
    endif()
    message(STATUS "install_consumer: pkg-config --cflags --libs ${package}: ${flags}")
    separate_arguments(flags UNIX_COMMAND "${flags}")
    run("compiling ${source} with pkg-config's flags"
        ${CXX} -std=c++17 -O2 ${SOURCE_DIR}/tests/consumer/${source} -o ${pc_build}/${program} ${flags})
  endforeach()
  run("iwavelet_consumer (pkg-config)" ${pc_build}/iwavelet_consumer ${pc_build}/icosphere.iwvl)
  message(STATUS "${run_output}")
  run("iwavelet_decoder_consumer (pkg-config)" ${pc_build}/iwavelet_decoder_consumer ${pc_build}/icosphere.iwvl 320)
  message(STATUS "${run_output}")
  file(READ ${pc_build}/icosphere.iwvl pc_stream HEX)
  file(READ ${WORK_DIR}/icosphere.iwvl cmake_stream HEX)
  if(NOT pc_stream STREQUAL cmake_stream)
    message(FATAL_ERROR "install_consumer: the pkg-config build's stream differs from the CMake build's")
  endif()
endif()

string(TIMESTAMP end "%s")
math(EXPR build_seconds "${built} - ${start}")
math(EXPR total_seconds "${end} - ${start}")
message(STATUS "install_consumer: passed in ${total_seconds} s (building and installing the project: ${build_seconds} s)")
