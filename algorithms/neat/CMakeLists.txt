# NEAT genomes and networks (SPEC §6): a static library other algorithms can use.
add_library(neuroevo_neat_genome STATIC genome.cpp network.cpp neat_policy.cpp)
add_library(neuroevo::neat_genome ALIAS neuroevo_neat_genome)
target_include_directories(neuroevo_neat_genome PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(neuroevo_neat_genome PUBLIC neuroevo::framework PRIVATE neuroevo_warnings fmt::fmt)

# The NEAT algorithm plug-in.
neuroevo_add_builtin(neuroevo_algorithm_neat SOURCES neat.cpp)
target_link_libraries(neuroevo_algorithm_neat PUBLIC neuroevo::neat_genome)
