# Behaviours: the arbiter of the head and the arms, and the behaviours that take them
# (looking now; poking and naming next).
add_library(gazed_behaviour STATIC arbiter.cc look_behaviour.cc pending_calls.cc)
gazed_warnings(gazed_behaviour)
target_link_libraries(gazed_behaviour PUBLIC gazed_stages)
