# interpreter library; see the module's sources.
