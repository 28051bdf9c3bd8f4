# corpus case: a tab in the indentation of a rule file
facts:
	- part(p1)
