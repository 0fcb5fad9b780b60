# Case-level tests: run the solver on small cases and check physical numbers.
