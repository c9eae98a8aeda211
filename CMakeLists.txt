cmake_minimum_required(VERSION 3.25)
project(surround VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(SURROUND_BUILD_TESTS "Build the unit, server and end-to-end tests" ON)
option(SURROUND_BUILD_BENCH "Build the benchmark programs" ON)
option(SURROUND_BUILD_SERVICE "Build the gRPC API, server and clients" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Helper: one library per core/ module with the layout
# core/<m>/include/surround/<m>/*.hpp and core/<m>/src/*.cpp.
function(surround_core_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(surround_${name} ${_srcs})
  add_library(surround::${name} ALIAS surround_${name})
  target_include_directories(surround_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(surround_${name} PUBLIC ${M_DEPS})
endfunction()

add_subdirectory(core)
if(SURROUND_BUILD_SERVICE)
  find_package(Protobuf REQUIRED)
  find_package(gRPC CONFIG REQUIRED)
  add_subdirectory(proto)
  add_subdirectory(server)
  add_subdirectory(client)
endif()
add_subdirectory(tools)

if(SURROUND_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SURROUND_BUILD_BENCH)
  add_subdirectory(bench)
endif()
