# Exchange model tests (issue: Exchange models)
