# Tests of the report domain.
