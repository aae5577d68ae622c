# Unit tests per library, service-level integration tests, benchmarks.
