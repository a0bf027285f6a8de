<?xml version="1.0"?>
<opencv_storage>
<image_width>1280</image_width>
<image_height>720</image_height>
<M1 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    910. 0. 6.4150000000000000e+02 0. 908. 3.5819999999999999e+02 0. 0.
    1.</data></M1>
<D1 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    -8.5000000000000006e-02 2.1000000000000001e-02
    4.0000000000000002e-04 -2.0000000000000001e-04 0.</data></D1>
<M2 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    905. 0. 6.3679999999999995e+02 0. 904. 3.6289999999999998e+02 0. 0.
    1.</data></M2>
<D2 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    -7.8000000000000000e-02 1.7000000000000001e-02
    -2.9999999999999997e-04 1.0000000000000000e-04 0.</data></D2>
<R type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    9.9965732497555726e-01 -1.3706155455696378e-04
    -2.6176589480742626e-02 0. 9.9998629224742674e-01
    -5.2359638314195796e-03 2.6176948307873149e-02
    5.2341695973856664e-03 9.9964362192028855e-01</data></R>
<T type_id="opencv-matrix">
  <rows>3</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    -100. 5.9999999999999998e-01 1.1000000000000001e+00</data></T>
</opencv_storage>
