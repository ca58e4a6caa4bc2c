# The detector loader's test models: tiny ONNX graphs with a fixed YOLOv5 or
# YOLOv8 output, written by tools/detector/make_test_model.py (python3-onnx).
find_program(CLASSMATE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(test_models "")
foreach(layout v5 v8 bad)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/models/yolo_${layout}.onnx")
  add_custom_command(OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/models"
    COMMAND ${CLASSMATE_PYTHON3} "${PROJECT_SOURCE_DIR}/tools/detector/make_test_model.py"
            --layout ${layout} --input 320x320 --out "${out}"
    DEPENDS "${PROJECT_SOURCE_DIR}/tools/detector/make_test_model.py"
    COMMENT "test model ${layout}")
  list(APPEND test_models "${out}")
endforeach()
add_custom_target(perception_test_models DEPENDS ${test_models})

classmate_test(perception_test
  SOURCES
    yolo_detector_test.cc
    geometric_detector_test.cc
    tracker_test.cc
    pipeline_test.cc
    recognition_test.cc
    live_perception_test.cc
  DEPS classmate_perception classmate_experiment classmate_sim classmate_world)
add_dependencies(perception_test perception_test_models)
target_compile_definitions(perception_test PRIVATE
  CLASSMATE_TEST_MODELS="${CMAKE_CURRENT_BINARY_DIR}/models")
