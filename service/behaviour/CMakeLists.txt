# Behaviours: the arbiter of the head and the arms, and the behaviours that take them
# (looking, poking; naming next), with the poke store and the orientation catalog its
# pokes teach.
add_library(gazed_behaviour STATIC arbiter.cc catalog_learning.cc look_behaviour.cc object_memory.cc pending_calls.cc poke_behaviour.cc poke_plan.cc poke_publisher.cc poke_run.cc
                                   poke_record.cc poke_store.cc)
gazed_warnings(gazed_behaviour)
target_link_libraries(gazed_behaviour PUBLIC gazed_stages gazed_recognition PRIVATE SQLite::SQLite3)
