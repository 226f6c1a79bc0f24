# config: see the folder's files
