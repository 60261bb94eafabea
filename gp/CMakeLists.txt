# Genetic programming on XML DOM subtrees (SPEC §12): genomes are tinyxml2 element trees, every
# operator acts on DOM elements, and the fitness is injected as a function, so this library
# has no physics (it does not link swarmbt_sim).
add_library(swarmbt_gp config.cpp crossover.cpp evaluation.cpp frame.cpp generation.cpp genome.cpp
            final_validation.cpp fitness_memory.cpp initialisation.cpp mutation.cpp primitive_set.cpp run.cpp selection.cpp simplification.cpp stored_individual.cpp structure_mutation.cpp validation.cpp)
target_link_libraries(swarmbt_gp PUBLIC swarmbt_xml Threads::Threads)
swarmbt_public(swarmbt_gp gp config.h evaluation.h final_validation.h fitness_memory.h frame.h genome.h primitive_set.h run.h stored_individual.h validation.h)
