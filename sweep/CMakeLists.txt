# sweep: see the folder's files
