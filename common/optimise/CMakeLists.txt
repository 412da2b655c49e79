# filled by the optimise work
