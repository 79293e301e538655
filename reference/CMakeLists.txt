# The independent reference: GLM and the standard library only, no GL.
shadecheck_module(shadecheck_reference ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_reference PUBLIC shadecheck_core glm::glm)
