,isst k#
