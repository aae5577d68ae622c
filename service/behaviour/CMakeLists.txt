# Behaviours: the arbiter of the head and the arms, and the behaviours that take them
# (looking, poking, finding by name), with the poke store, the orientation catalog its
# pokes teach, and the words for what was poked.
add_library(gazed_behaviour STATIC arbiter.cc catalog_learning.cc find_behaviour.cc lexicon.cc look_behaviour.cc object_memory.cc
                                   pending_calls.cc poke_behaviour.cc poke_plan.cc poke_publisher.cc poke_run.cc poke_record.cc
                                   poke_store.cc sqlite_file.cc word_store.cc)
gazed_warnings(gazed_behaviour)
target_link_libraries(gazed_behaviour PUBLIC gazed_stages gazed_recognition PRIVATE SQLite::SQLite3)
