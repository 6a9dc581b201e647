# grammar library; see the module's sources.
