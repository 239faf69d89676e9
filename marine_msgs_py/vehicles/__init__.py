"""Vehicle description files shipped with the package (one YAML file per vehicle)."""
