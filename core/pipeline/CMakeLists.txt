surround_core_module(pipeline DEPS surround::common surround::camera surround::ego surround::tracking ${OpenCV_LIBS})
