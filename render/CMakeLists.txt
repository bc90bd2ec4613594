# wiresim_render: headless frames (OSMesa + cairo + libpng). The renderer proper reads only its
# own plain scene types; frames.cc translates a run's results (src/sim: results.json as read, the
# world recorded with them) into scenes. It never reads a job, its motion or its STL files.
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(WIRESIM_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(WIRESIM_CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(WIRESIM_FREETYPE REQUIRED IMPORTED_TARGET freetype2)

add_library(wiresim_render STATIC
  annotations.cc
  camera.cc
  colormap.cc
  colour_field.cc
  frames.cc
  framebuffer.cc
  framing.cc
  lighting.cc
  osmesa_context.cc
  png_writer.cc
  renderer.cc
  tessellate.cc
  text_overlay.cc
  video.cc
  vtk_export.cc
  world_parts.cc
)
target_include_directories(wiresim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wiresim_render
  PUBLIC Eigen3::Eigen wiresim_sim wiresim_reports fmt::fmt
  PRIVATE PkgConfig::WIRESIM_OSMESA PkgConfig::WIRESIM_CAIRO PkgConfig::WIRESIM_FREETYPE
          PNG::PNG Threads::Threads)
