# One library per room. A room links only the rooms below it, so a lower layer can never
# include a higher one: beam -> contact -> solver -> robot -> job -> sim -> verify -> sweep ->
# reports -> render -> cli (reports/ and render/ are top-level folders; tests/layering checks the
# includes).
function(wiresim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${WIRESIM_SOURCE_ROOT})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

foreach(room beam contact solver robot job sim verify sweep cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
