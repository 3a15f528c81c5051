# Plug-ins built exactly as an outside user would build them: against the SDK only, loaded at run time.
