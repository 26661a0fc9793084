# CLI added below
