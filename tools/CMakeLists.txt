# Command-line tools: each tools/<name>/CMakeLists.txt builds build/bin/surround-<name>.

# The tools' and clients' command-line parser (client/common/cli_args): plain C++, a library of
# its own so that tools build without the gRPC service too.
add_library(surround_cli ${CMAKE_SOURCE_DIR}/client/common/cli_args.cpp)
target_include_directories(surround_cli PUBLIC ${CMAKE_SOURCE_DIR}/client/common)
target_link_libraries(surround_cli PUBLIC surround::common)
file(GLOB _tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${_tool_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
