materials:
	alu: 1
