# The independent reference: GLM and the standard library only, no GL.
shadecheck_module(shadecheck_reference ${CMAKE_CURRENT_SOURCE_DIR})
# The rasteriser's internal parts (reference/raster/), beside the module's own folder.
file(GLOB raster_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/raster/*.cc)
target_sources(shadecheck_reference PRIVATE ${raster_sources})
target_link_libraries(shadecheck_reference PUBLIC shadecheck_core glm::glm)
# No multiply-add fused behind the formulas' backs: the double value and its lanes
# (reference/lanes.h) round each operation as written, whatever instructions a clone may use.
target_compile_options(shadecheck_reference PRIVATE -ffp-contract=off)
