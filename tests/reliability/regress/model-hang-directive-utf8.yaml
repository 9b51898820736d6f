%maters¹:
	alu: 3
