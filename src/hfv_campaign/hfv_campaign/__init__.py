"""Campaigns: many offline closed-loop runs over a declared space, one Parquet row per run."""
