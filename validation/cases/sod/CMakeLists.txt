# The Sod shock tube, 400 particles, constant h (§1.1, Fig. 1): L1 errors and
# profiles against the exact Riemann solution.
sph_validation_case(NAME sod
  DECKS sod.toml
  REPORT sod_validation.cpp
  TEST test_sod.cpp
  RUN ${PROJECT_SOURCE_DIR}/cases/sod.toml --out ${PROJECT_SOURCE_DIR}/reports/sod --threads 2)
