<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QObject</name>
    <message>
        <source>Plans washing paths on live depth data for an assistive bath robot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera to open (default: sim:box-static).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save a picture of the window to FILE after a few seconds, then quit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The camera could not be opened: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bath::CloudView</name>
    <message>
        <source>The 3-D view is not available here: this session has no display with OpenGL.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The 3-D view is not available: OpenGL could not be started on this display.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The 3-D view needs OpenGL 3.2; this display offers %1.%2.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bath::DepthImageView</name>
    <message>
        <source>Depth image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for the camera…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bath::MainWindow</name>
    <message>
        <source>Bath assistant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3-D view of the camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready. Nothing is moving.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stops the arm at once (Space or Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset 3-D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Bath assistant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bath assistant %1
Plans washing paths on live depth data for an assistive bath robot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped by you. Nothing is moving.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No camera connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera: %1 · %2 frames/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera: %1 · paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera: %1 · recording ended</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera problem: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera: %1 · stopped</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>bath::VtkGLWidget</name>
    <message>
        <source>The 3-D view needs OpenGL 3.2; this display offers %1.%2.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
