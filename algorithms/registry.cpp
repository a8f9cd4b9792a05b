// placeholder, replaced with the registry
