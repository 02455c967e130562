# The Rayleigh-Taylor instability (§1.2, Fig. 2): the seeded mode's growth
# against linear theory.
sph_validation_case(NAME rayleigh_taylor
  DECKS rayleigh_taylor.toml
  SOURCES rt_case.cpp
  REPORT rt_report.cpp
  TEST test_rayleigh_taylor.cpp
  RUN --out ${PROJECT_SOURCE_DIR}/reports/rayleigh_taylor --threads 2)
