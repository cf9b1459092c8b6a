# Data flows one way: anim -> bvh -> synth -> db -> search -> matcher -> (pose, env) -> crowd.
# io (files written atomically) is a leaf the writers use.
mmrl_add_module(io)
# quality measures what the matcher plays (native eval and the wasm Character feed it).
mmrl_add_module(anim)
mmrl_add_module(bvh DEPS mmrl_anim mmrl_io)
mmrl_add_module(synth DEPS mmrl_bvh)
mmrl_add_module(db DEPS mmrl_synth)
mmrl_add_module(search DEPS mmrl_db)
mmrl_add_module(matcher DEPS mmrl_search)
mmrl_add_module(env DEPS mmrl_matcher)
mmrl_add_module(pose DEPS mmrl_matcher)
mmrl_add_module(quality DEPS mmrl_env mmrl_pose)
mmrl_add_module(crowd DEPS mmrl_env mmrl_pose)

add_library(mmrl_core INTERFACE)
target_link_libraries(mmrl_core INTERFACE mmrl_io mmrl_anim mmrl_bvh mmrl_synth mmrl_db mmrl_search mmrl_matcher mmrl_env mmrl_quality mmrl_pose mmrl_crowd)
