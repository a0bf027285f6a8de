stereotrack_add_library(viz
  SRCS ball_overlay.cc ball_plot.cc coverage_image.cc handwriting_plot.cc markerpen_overlay.cc overlay_video.cc
       pen_overlay.cc plane_overlay.cc trajectory_plot.cc viewer.cc
  DEPS stereotrack::calib opencv_imgproc opencv_videoio opencv_highgui)

stereotrack_add_test(viz_test
  SRCS ball_overlay_test.cc markerpen_overlay_test.cc plane_overlay_test.cc
  DEPS stereotrack::viz)
