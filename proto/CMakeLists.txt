# The v1 API as one library target, generated in the build tree.
find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

set(_protos
  ${CMAKE_CURRENT_SOURCE_DIR}/surround/v1/sensor.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/surround/v1/result.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/surround/v1/perception_service.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/grpc/health/v1/health.proto)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${_gen})

add_library(surround_proto ${_protos})
add_library(surround::proto ALIAS surround_proto)
target_link_libraries(surround_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(surround_proto SYSTEM PUBLIC ${_gen})
protobuf_generate(TARGET surround_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${_gen})
protobuf_generate(TARGET surround_proto LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=${GRPC_CPP_PLUGIN}"
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${_gen})
