# engine/: devs (discrete events), mbd (multibody), solve (integrators), plugin, env (sea and
# air), scenario, io.
# Sub-folders are added in dependency order; each is optional until it exists.
foreach(layer devs mbd solve plugin env scenario io)
  scn_add_subdirectory_if_present(${layer})
endforeach()
