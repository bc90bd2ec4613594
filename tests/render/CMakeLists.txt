wiresim_test(test_render
  SOURCES
    camera_test.cc
    colormap_test.cc
    colour_field_test.cc
    frames_test.cc
    png_writer_test.cc
    renderer_test.cc
    robot_parts_test.cc
    tessellate_test.cc
    text_overlay_test.cc
  DEPS wiresim_render wiresim_job)
