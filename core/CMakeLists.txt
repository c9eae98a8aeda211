# One library per module; each module's CMakeLists calls surround_core_module().
foreach(module common camera drive ego tracking eval datasets sim lane dpdm lcm detect track fusion learn lcm_eval hud pipeline fusion_eval)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
