Save session.doc
