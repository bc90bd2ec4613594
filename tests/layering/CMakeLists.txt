# The rooms' include layering (README "Layout"): a scan of the sources, no wiresim library.
wiresim_test(test_layering
  SOURCES
    include_layers.cc
    layering_test.cc
)
