wiresim_test(test_render
  SOURCES
    camera_test.cc
    colormap_test.cc
    annotated_frames_test.cc
    colour_field_test.cc
    frames_test.cc
    framing_test.cc
    gltf_writer_test.cc
    png_writer_test.cc
    renderer_test.cc
    results_only_test.cc
    sliding_markers_test.cc
    tessellate_test.cc
    tool_clamp_visible_test.cc
    text_overlay_test.cc
    viewer_test.cc
    vtk_export_test.cc
    world_parts_test.cc
  DEPS wiresim_render wiresim_job)

# The ParaView export read back by VTK itself: Debian's interpreter, since python3-vtk9 is a
# Debian package (scripts/setup --tests installs it).
add_test(NAME vtk_export_loads_in_vtk
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk.py $<TARGET_FILE:wiresim>
          ${CMAKE_CURRENT_BINARY_DIR}/vtk_check)

# viewer.html in headless Chromium from a file:// URL (SwiftShader WebGL): pixels, the time
# slider and a click on the cable against results.json (scripts/setup --tests installs chromium).
add_test(NAME viewer_opens_in_chromium
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_viewer.py $<TARGET_FILE:wiresim>
          ${CMAKE_CURRENT_BINARY_DIR}/viewer_check)

# GCC 12 warns of a std::function member "maybe used uninitialized" inside libstdc++'s <regex>
# when this test is built -O2 with the sanitizers (a false positive in the library's own code).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(vtk_export_test.cc PROPERTIES COMPILE_OPTIONS
                              "-Wno-maybe-uninitialized")
endif()
