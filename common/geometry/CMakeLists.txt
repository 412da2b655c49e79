# filled by the geometry work
