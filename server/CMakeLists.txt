# surround_convert: proto <-> core, shared by the server and the clients.
add_library(surround_convert convert.cpp)
target_include_directories(surround_convert PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(surround_convert PUBLIC surround::proto surround::pipeline surround::camera)

add_library(surround_server_lib server_config.cpp session.cpp perception_service.cpp surround_server.cpp)
target_include_directories(surround_server_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(surround_server_lib PUBLIC surround_convert surround::pipeline surround::common
                      gRPC::grpc++ gRPC::grpc++_reflection Boost::headers Threads::Threads)

add_executable(surround-server main.cpp)
target_link_libraries(surround-server PRIVATE surround_server_lib)
