# renderer library; see the module's sources.
