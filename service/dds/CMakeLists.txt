# The DDS participant, endpoints, topics, message mapping and publishers (gazectl links this).
add_library(gazed_dds STATIC dds_messages.cc dds_participant.cc publishers.cc topics.cc)
gazed_warnings(gazed_dds)
target_link_libraries(gazed_dds PUBLIC gazed_base gazed_proto fastrtps)
