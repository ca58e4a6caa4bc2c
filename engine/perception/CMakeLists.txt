# engine/perception: obstacles from the LiDAR and the depth camera, tracked,
# and recognised by a single-stage detector (seed 001) run through OpenCV's
# DNN module. No Qt, no VTK, no sockets; PCL and OpenCV inside (only in .cc
# files: geometric_detector.cc is the one PCL translation unit).
find_package(Threads REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
find_package(PCL 1.10 REQUIRED COMPONENTS common filters search kdtree segmentation sample_consensus)
classmate_library(classmate_perception
  SOURCES
    detection_classes.cc
    image_truth.cc
    yolo_detector.cc
    geometric_detector.cc
    recognition_fusion.cc
    tracker.cc
    mapped_structure.cc
    pipeline.cc
    recognition_score.cc
    live_perception.cc
  PUBLIC_DEPS classmate_world classmate_common classmate_slam Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_dnn ${PCL_LIBRARIES})
target_include_directories(classmate_perception SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
target_compile_definitions(classmate_perception PRIVATE ${PCL_DEFINITIONS})
