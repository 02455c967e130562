# The explosion in a gas disk (§1.4, Figs. 5-7) against the cylindrical
# Sedov-Taylor solution.
sph_validation_case(NAME explosion
  DECKS explosion.toml
  SOURCES explosion_case.cpp
  REPORT explosion_report.cpp
  TEST test_explosion.cpp
  RUN --out ${PROJECT_SOURCE_DIR}/reports/explosion --threads 2)
