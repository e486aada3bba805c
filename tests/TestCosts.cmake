# Read by ctest after the Catch2 test lists (TEST_INCLUDE_FILES): the COST of the long Catch2
# tests, in seconds under ASan on the 2-core CI machine (stage-1-only tests: 3x their stage-1
# time). With -j2 ctest starts the most costly tests first, so that a long test does not run
# alone at the end; without these a fresh build dir (CI) has no cost data and starts tests in
# the order they were defined. ctest's own Testing/Temporary/CTestCostData.txt, once written,
# takes over. A name that no longer exists is ignored; re-measure when the suite changes much.
set_tests_properties(
  [=[editor:soak: 100,000 random edits keep every restriction, the LUT in step and memory flat]=]
  PROPERTIES COST 175)
set_tests_properties(
  [=[cli:shapetf render: --view names are the LPS patient views, the phantom looks from above]=]
  PROPERTIES COST 29)
set_tests_properties(
  [=[image:edge volumes: 512 x 512 x 1000 16-bit goes up as bricks and renders like one texture]=]
  [=[image:soak: 1,000 frames with TF changes and 100 volume loads keep memory and GL objects bounded]=]
  PROPERTIES COST 20)
set_tests_properties(
  [=[image:shapetf render --interpolation: cubic by default, linear differs, bad values refused]=]
  [=[image:quality: the aneurism with aneurism_vessels is within 38 dB of 8x the samples per ray]=]
  [=[cli:shapetf render --renderer raycast with a 2D TF warns and draws the value envelope]=]
  [=[networks:networks: pca2d.iv stores the 2D expert set, renders like its reference, its slider moves the band]=]
  [=[networks:networks: tf2d.iv renders like its reference, without the red veil of 1D CTA_1 on the bone]=]
  [=[image:quality: the TotalSegmentator CTA with cta_01 is within 38 dB of 8x the samples per ray]=]
  PROPERTIES COST 16)
set_tests_properties(
  [=[cli:shapetf pca: bad input exits 2 with a message]=]
  [=[interop:import -> export reproduces each Slicer preset within 1/255]=]
  [=[image:shapetf render --renderer raycast renders, repeatably, and replaces a network's slicer]=]
  [=[editor:random drags keep every restriction and the LUT follows]=]
  [=[cli:pca expert-2d at 256^3 remakes the shipped cta_01_2d.iv and cta_07_2d.iv byte for byte]=]
  [=[cli:shapetf render --tf renders a 2D TF: unlike 1D CTA_1, and as 1D once converted]=]
  PROPERTIES COST 11)
set_tests_properties(
  [=[image:quality: the phantom with cta_01 is within 38 dB of 8x the samples per ray]=]
  [=[image:orientation: NIfTI sform and qform, NRRD and DICOM put the marker where the raw LPS volume has it]=]
  [=[cli:convert --to 2d is lossless: every row of the 2D LUT is the 1D LUT, for all twelve CTA TFs]=]
  [=[cli:bad input exits 2 with a message naming the file and line]=]
  [=[image:pre-integrated slicing matches the CPU reference on both paths and shaded]=]
  PROPERTIES COST 8)
