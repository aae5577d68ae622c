# recognition tests: each piece on synthetic images (figure 4-9's disc and square, straight
# edges and lines, shapes standing in for poked views), no simulator.
gazed_test(recognition_test
  SOURCES patch_code_test.cc orientation_catalog_test.cc boundary_samples_test.cc orientation_filter_test.cc
          steerable_filter_test.cc oriented_regions_test.cc pair_hash_test.cc view_signature_test.cc known_objects_test.cc
          view_clusters_test.cc
  LIBS gazed_recognition)
