# filled by the trace work
