find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
classmate_library(classmate_io
  SOURCES
    log_data.cc
    carmen_reader.cc
    rosbag_reader.cc
    trajectory_io.cc
    relations.cc
    map_writer.cc
    map_reader.cc
    slam_map_file.cc
    pgm_image.cc
    chunk_file.cc
    session_codec.cc
    session_writer.cc
    session_reader.cc
    session_log.cc
    movingai.cc
    rgbd_dataset.cc
    camera_mount_file.cc
    ply_file.cc
  PUBLIC_DEPS classmate_common
  PRIVATE_DEPS ZLIB::ZLIB BZip2::BZip2 yaml-cpp opencv_core opencv_imgcodecs opencv_imgproc)
# OpenCV reads the RGB-D datasets' PNG and JPEG images (rgbd_dataset.cc).
target_include_directories(classmate_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
