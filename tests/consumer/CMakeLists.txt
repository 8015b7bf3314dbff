# A project that uses an installed draco_iwavelet (tests/test_install_consumer.cmake builds it with
# CMAKE_PREFIX_PATH set to the prefix):
#   iwavelet_consumer          draco_iwavelet::iwavelet: encodes and decodes a mesh, compares with Draco
#   iwavelet_decoder_consumer  draco_iwavelet::decoder alone: decodes the stream the first one writes
cmake_minimum_required(VERSION 3.18)
project(draco_iwavelet_consumer LANGUAGES CXX)

find_package(draco_iwavelet 0.1 CONFIG REQUIRED)

add_executable(iwavelet_consumer main.cc)
target_link_libraries(iwavelet_consumer PRIVATE draco_iwavelet::iwavelet)

add_executable(iwavelet_decoder_consumer decode_main.cc)
target_link_libraries(iwavelet_decoder_consumer PRIVATE draco_iwavelet::decoder)
