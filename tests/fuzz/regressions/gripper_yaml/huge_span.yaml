name: huge
type: multi_finger
fingers: {count: 3, span: 1e20}
