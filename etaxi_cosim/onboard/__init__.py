"""onboard layer."""
