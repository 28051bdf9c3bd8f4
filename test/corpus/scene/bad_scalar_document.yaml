# corpus case: a document that is one scalar
just some words
