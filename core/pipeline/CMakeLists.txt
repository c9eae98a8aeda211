surround_core_module(pipeline DEPS surround::common surround::camera surround::ego surround::tracking surround::lane surround::dpdm surround::lcm surround::detect surround::track ${OpenCV_LIBS})
