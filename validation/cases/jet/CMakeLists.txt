# The cumulative jet (§1.3, Figs. 3-4): jet velocity against the paper and
# the BMPT theory.
sph_validation_case(NAME jet
  DECKS jet.toml
  SOURCES jet_case.cpp
  REPORT jet_report.cpp
  TEST test_jet.cpp
  RUN --out ${PROJECT_SOURCE_DIR}/reports/jet --threads 2)
