# The robot link: wire protocol, security, robot daemon, console client,
# recording/replay (docs/protocol.md). Only this folder sees Boost.Asio.
find_package(Protobuf REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(CLI11 REQUIRED)

option(CLASSMATE_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

# Generated code is compiled without our warning set.
# protoc runs from the repository root, so the generated header is included as
# "net/proto/classmate.pb.h".
set(CLASSMATE_PROTO_OUT ${PROJECT_BINARY_DIR}/net/proto)
add_custom_command(
  OUTPUT ${CLASSMATE_PROTO_OUT}/classmate.pb.cc ${CLASSMATE_PROTO_OUT}/classmate.pb.h
  COMMAND protobuf::protoc -I ${PROJECT_SOURCE_DIR} --cpp_out=${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/net/proto/classmate.proto
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/classmate.proto protobuf::protoc
  COMMENT "protoc net/proto/classmate.proto")
add_library(classmate_net_proto STATIC ${CLASSMATE_PROTO_OUT}/classmate.pb.cc)
target_compile_features(classmate_net_proto PUBLIC cxx_std_17)
target_include_directories(classmate_net_proto SYSTEM PUBLIC ${PROJECT_BINARY_DIR})
target_link_libraries(classmate_net_proto PUBLIC protobuf::libprotobuf)
set_target_properties(classmate_net_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Framing, cryptography and the handshake: no sockets, fuzzable.
classmate_library(classmate_net_core
  SOURCES frame.cc crypto.cc handshake.cc
  PUBLIC_DEPS classmate_net_proto
  PRIVATE_DEPS OpenSSL::Crypto)

# The robot's safety layer: plain C++, no sockets, no protobuf.
classmate_library(classmate_safety
  SOURCES safety.cc safety_config.cc corridor_returns.cc
  PUBLIC_DEPS classmate_common)

# The simulated base described for the safety layer (DescribeBase): the
# daemon's simulator backend and the headless experiments share it.
classmate_library(classmate_safety_sim
  SOURCES sim_base.cc
  PUBLIC_DEPS classmate_safety classmate_sim)

classmate_library(classmate_net
  SOURCES
    convert.cc
    console_messages.cc
    auth_throttle.cc
    log_limiter.cc
    recording.cc
    limits.cc
    lease.cc
    connection.cc
    server.cc
    server_session.cc
    server_navigation.cc
    navigation_router.cc
    client.cc
    replay_backend.cc
    image_coder.cc
    realtime.cc
    robot_host.cc
  PUBLIC_DEPS classmate_net_core classmate_safety classmate_common Boost::system Threads::Threads
  PRIVATE_DEPS opencv_core opencv_imgcodecs)
target_include_directories(classmate_net SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# GCC 12 reports -Wnull-dereference inside Boost.Asio's inlined scheduler
# (boost/asio/detail/impl/scheduler.ipp), not in our code.
set(CLASSMATE_ASIO_WARNING_FIX -Wno-null-dereference)
target_compile_options(classmate_net PRIVATE ${CLASSMATE_ASIO_WARNING_FIX})

# The simulator as a backend of the daemon (kept apart: classmate_net does not need the simulator).
classmate_library(classmate_net_sim
  SOURCES sim_backend.cc builtin_robot.cc
  PUBLIC_DEPS classmate_net classmate_safety_sim classmate_sim)

add_executable(classmate-robot robot_main.cc)
classmate_target_defaults(classmate-robot)
target_link_libraries(classmate-robot PRIVATE classmate_net classmate_net_sim classmate_world classmate_io CLI11::CLI11)
target_compile_options(classmate-robot PRIVATE ${CLASSMATE_ASIO_WARNING_FIX})



add_executable(classmate_link_bench bench/link_bench.cc)
classmate_target_defaults(classmate_link_bench)
target_link_libraries(classmate_link_bench PRIVATE classmate_net CLI11::CLI11)
target_compile_options(classmate_link_bench PRIVATE ${CLASSMATE_ASIO_WARNING_FIX})

if(CLASSMATE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CLASSMATE_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  add_executable(classmate_frame_fuzzer fuzz/frame_fuzzer.cc)
  classmate_target_defaults(classmate_frame_fuzzer)
  target_link_libraries(classmate_frame_fuzzer PRIVATE classmate_net)
  target_link_options(classmate_frame_fuzzer PRIVATE -fsanitize=fuzzer)
endif()

# Regenerates net/fuzz/corpus (committed): classmate_fuzz_corpus net/fuzz/corpus
add_executable(classmate_fuzz_corpus fuzz/make_corpus.cc)
classmate_target_defaults(classmate_fuzz_corpus)
target_link_libraries(classmate_fuzz_corpus PRIVATE classmate_net_core)

# The safety layer on the simulator: protective stops, stop times, control cycles (docs/benchmarks.md).
add_executable(classmate_safety_bench bench/safety_bench.cc)
classmate_target_defaults(classmate_safety_bench)
target_link_libraries(classmate_safety_bench PRIVATE classmate_net classmate_net_sim classmate_world CLI11::CLI11)
