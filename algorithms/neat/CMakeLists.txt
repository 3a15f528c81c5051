# NEAT genomes and networks (SPEC §6): a static library; the algorithm plug-in builds on it.
add_library(neuroevo_neat_genome STATIC genome.cpp network.cpp)
add_library(neuroevo::neat_genome ALIAS neuroevo_neat_genome)
target_include_directories(neuroevo_neat_genome PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(neuroevo_neat_genome PUBLIC neuroevo::framework PRIVATE neuroevo_warnings fmt::fmt)
