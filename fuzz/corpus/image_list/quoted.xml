<?xml version="1.0"?>
<opencv_storage>
<imagelist>
"a b.png" c.png</imagelist>
</opencv_storage>
