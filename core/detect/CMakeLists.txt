# The top-level find_package(OpenCV) does not ask for objdetect (cv::CascadeClassifier); ask here, so
# ${OpenCV_LIBS} in this directory also names opencv_objdetect (and opencv_ml for the linear SVM).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc objdetect ml)
surround_core_module(detect DEPS surround::common ${OpenCV_LIBS})
