Save session.txt
