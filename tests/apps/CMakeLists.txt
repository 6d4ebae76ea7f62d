# Tests of the report and config domains and the CLI.
