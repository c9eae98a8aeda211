# Active learning (issue 5): sample archive, oracles, query functions, retraining rounds.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs objdetect ml)
surround_core_module(learn DEPS surround::detect surround::eval ${OpenCV_LIBS})
target_link_libraries(surround_learn PRIVATE nlohmann_json::nlohmann_json)
