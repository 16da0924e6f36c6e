# CLI contract tests (added by the CLI work).
