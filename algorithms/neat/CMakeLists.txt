# NEAT genomes and networks (docs/design.md §6): a static library other algorithms can use.
add_library(neuroevo_neat_genome STATIC genome.cpp network.cpp neat_policy.cpp)
add_library(neuroevo::neat_genome ALIAS neuroevo_neat_genome)
neuroevo_module_includes(neuroevo_neat_genome)
target_link_libraries(neuroevo_neat_genome PUBLIC neuroevo::framework PRIVATE neuroevo_warnings fmt::fmt)

# The NEAT algorithm plug-in.
neuroevo_add_builtin(neuroevo_algorithm_neat SOURCES neat.cpp REGISTER neuroevo::neat::register_neat)
target_link_libraries(neuroevo_algorithm_neat PUBLIC neuroevo::neat_genome)
