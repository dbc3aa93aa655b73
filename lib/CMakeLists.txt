# One folder per module of the stack, lowest first (the layer order of
# docs/architecture.md#layer-order; tests/architecture/check_layers.sh holds the two to the same
# order). Headers are included as "module/header.hpp".
set(TSS_BLOCKS io schedule filter path scaling estimation sensor mujoco_model control scenario simulation render plots runner sweep)

# tss_target_headers(TARGET [HEADER...]): the headers TARGET exports, by default every .hpp of
# the folder that no earlier call in the folder claimed. They are linked into an include folder
# of the target's own, <build>/include/<target>/<module>/, so "module/header.hpp" is found only
# by code that links TARGET: a module cannot use a header of a library it does not depend on.
# Installed, the headers go to <prefix>/include/tss/<module>/ and TARGET is exported as
# tss::<module name without tss_> (tssTargets.cmake, see the top-level CMakeLists.txt).
function(tss_target_headers target)
  get_filename_component(module ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  get_directory_property(claimed TSS_CLAIMED_HEADERS)
  set(headers ${ARGN})
  if(NOT headers)
    file(GLOB headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.hpp)
    if(claimed)
      list(REMOVE_ITEM headers ${claimed})
    endif()
  endif()
  set_property(DIRECTORY APPEND PROPERTY TSS_CLAIMED_HEADERS ${headers})

  set(root ${PROJECT_BINARY_DIR}/include/${target})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root}/${module})
  foreach(header IN LISTS headers)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${header} ${root}/${module}/${header} SYMBOLIC)
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PUBLIC)
  endif()
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${root}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tss>)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tss/${module})
  string(REGEX REPLACE "^tss_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${target} EXPORT tssTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

foreach(block IN LISTS TSS_BLOCKS)
  add_subdirectory(${block})
endforeach()
