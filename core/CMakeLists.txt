# The vocabulary every stage speaks, the independent reference included: values, meshes, errors.
shadecheck_module(shadecheck_core ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_core PUBLIC glm::glm)
