# segmentation tests: each piece on synthetic images (figure 3-7's cut examples, a bar
# striking a square), no simulator.
gazed_test(segmentation_test
  SOURCES colour_refinement_test.cc min_cut_test.cc apparent_motion_test.cc contact_detector_test.cc poke_segmentation_test.cc
          poke_watcher_test.cc region_features_test.cc
  LIBS gazed_segmentation)
