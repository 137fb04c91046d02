add_executable(env_bench env_bench.cc)
target_compile_options(env_bench PRIVATE ${OBSPACE_WARNINGS})
target_link_libraries(env_bench PRIVATE obspace_lib obspace_tcmalloc)

add_executable(obs_bench obs_bench.cc)
target_compile_options(obs_bench PRIVATE ${OBSPACE_WARNINGS})
target_link_libraries(obs_bench PRIVATE obspace_lib obspace_tcmalloc)

add_executable(sac_bench sac_bench.cc)
target_compile_options(sac_bench PRIVATE ${OBSPACE_WARNINGS})
target_link_libraries(sac_bench PRIVATE obspace_torch)
