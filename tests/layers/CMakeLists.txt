# The build's layer check (cmake/CheckLayers.cmake) on small fixtures: it must refuse an
# include that runs up the layers and accept the declared ones.
function(layer_check_test name folder uses fixture expect)
  add_test(NAME layers.${name}
           COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DFOLDER=${folder} -DUSES=${uses}
                   -DFILE=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/${fixture} "-DEXPECT=${expect}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
endfunction()

layer_check_test(refuses_higher_layer sim/mem sim/engine includes_higher_layer.h
                 "includes_higher_layer.h includes \"sim/core/ri5cy_core.h\": sim/core is not a declared dependency of sim/mem")
layer_check_test(accepts_declared_layers sim/mem sim/engine includes_declared_layers.h pass)
layer_check_test(refuses_undeclared_layer sim/mem "" includes_declared_layers.h
                 "sim/engine is not a declared dependency of sim/mem")
layer_check_test(refuses_relative_path sim/mem sim/engine includes_relative.h "name a folder from the source root")
# A generic model may not include the GAP8 chip's parameter header (its parameters live next to it).
layer_check_test(refuses_chip_params sim/core sim/isa includes_params.h
                 "platform/gap8 is not a declared dependency of sim/core")
layer_check_test(refuses_platform sim/core sim/isa includes_platform.h
                 "platform/gap8 is not a declared dependency of sim/core")
layer_check_test(refuses_chip_params_in_kernels kernels/net "" includes_params.h
                 "platform/gap8 is not a declared dependency of kernels/net")
# Two folders that declare each other would pass the include check: the configure refuses the cycle.
add_test(NAME layers.finds_cycle COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P
                                         ${CMAKE_CURRENT_SOURCE_DIR}/expect_cycle.cmake)
