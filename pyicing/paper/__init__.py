"""The paper (Lampton & Valasek 2007): its numbers, conditions and cases, the derivation of
the XML's numbers, the generated files, the linear reference and its method, the report."""
