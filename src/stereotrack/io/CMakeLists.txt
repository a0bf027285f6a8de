stereotrack_add_library(io
  SRCS atomic_file.cc capture_source.cc csv.cc fault_injection.cc file_storage_reader.cc
       frame_source.cc
       frame_timestamps.cc live_clock.cc
       image_files_source.cc image_list.cc ipv4_address.cc line_file.cc line_outputs.cc middlebury_calib.cc
       pair_by_time.cc ply_file.cc pose_csv.cc rig_file.cc ros_camera_info.cc serial_line_port.cc
       stereo_source.cc tcp_line_client.cc tcp_line_server.cc udp_line_sender.cc well_formed_xml.cc
       yaml_to_file_storage.cc
  DEPS stereotrack::core opencv_imgcodecs opencv_imgproc opencv_videoio
  PRIVATE_DEPS spdlog::spdlog EXPAT::EXPAT PkgConfig::YAML)

stereotrack_add_test(io_test
  SRCS csv_test.cc fault_injection_test.cc frame_source_test.cc line_file_test.cc frame_timestamps_test.cc pair_by_time_test.cc
       rig_file_test.cc stereo_source_test.cc
       serial_line_port_test.cc tcp_line_client_test.cc tcp_line_server_test.cc
       line_outputs_test.cc middlebury_calib_test.cc
  DEPS stereotrack::io
  LABELS asan)
