add_executable(surround-detect main.cpp)
target_link_libraries(surround-detect PRIVATE surround::detect surround::eval ${OpenCV_LIBS})
# Where surround-detect finds the shipped default model when --model is absent (SURROUND_MODELS overrides).
target_compile_definitions(surround-detect PRIVATE SURROUND_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
