<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>CameraView</name>
    <message>
        <location filename="../gui/camera_view.cc" line="+53"/>
        <source>no camera image</source>
        <translation>无摄像头画面</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
</context>
<context>
    <name>ConnectDialog</name>
    <message>
        <location filename="../gui/connect_dialog.cc" line="+15"/>
        <source>Connect to a robot</source>
        <translation>连接机器人</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The robot&apos;s address and port, e.g. 192.168.1.20:7447</source>
        <translation>机器人的地址和端口，例如 192.168.1.20:7447</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot (host:port):</source>
        <translation>机器人（主机:端口）：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The pairing key set on the robot; without it the robot does not move</source>
        <translation>机器人上设置的配对密钥；没有它，机器人不会动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pairing key:</source>
        <translation>配对密钥：</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Built-in simulated robot</source>
        <translation>内置模拟机器人</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The simulated classroom robot that comes with the console</source>
        <translation>控制台自带的模拟教室机器人</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Write the robot&apos;s address as host:port, e.g. 192.168.1.20:7447.</source>
        <translation>请按 主机:端口 的格式填写机器人地址，例如 192.168.1.20:7447。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Enter the robot&apos;s pairing key.</source>
        <translation>请输入机器人的配对密钥。</translation>
    </message>
</context>
<context>
    <name>ConsoleController</name>
    <message>
        <location filename="../gui/console_controller.cc" line="+72"/>
        <source>Could not open the world: %1</source>
        <translation>无法打开世界：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Could not open the world %1: out of memory</source>
        <translation>无法打开世界 %1：内存不足</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Could not open the world %1: %2</source>
        <translation>无法打开世界 %1：%2</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>The built-in robot needs a world; open one first.</source>
        <translation>内置机器人需要一个世界，请先打开一个。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The built-in robot did not start: %1</source>
        <translation>内置机器人未能启动：%1</translation>
    </message>
    <message>
        <location line="+100"/>
        <source>The obstacle detector is off (%1); obstacles are still found with the laser and the depth camera.</source>
        <translation>障碍物检测器已关闭（%1）；仍通过激光雷达和深度相机发现障碍物。</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>The SLAM engine did not start: %1</source>
        <translation>SLAM 引擎未能启动：%1</translation>
    </message>
    <message>
        <location filename="../gui/console_controller_maps.cc" line="+25"/>
        <source>A map is being opened; try again when it is done.</source>
        <translation>正在打开地图，请等它完成后再试。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The map is being saved; try again when it is done.</source>
        <translation>正在保存地图，请等它完成后再试。</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Open %1 to localize on it or to continue mapping it.</source>
        <translation>打开 %1 只能用来在上面定位或继续建图。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Could not open the map: %1</source>
        <translation>无法打开地图：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is a map_server map: it can be localized on, but continuing needs a Classmate map (.cmap).</source>
        <translation>%1 是 map_server 地图：可以在上面定位，但继续建图需要 Classmate 地图 (.cmap)。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not open the map: its places and zones are unreadable: %1</source>
        <translation>无法打开地图：无法读取它的地点和区域：%1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The map was opened, but its camera landmarks are unusable (%1): the robot is localized by the laser alone.</source>
        <translation>地图已打开，但其相机地标无法使用（%1）：机器人仅靠激光定位。</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>The map has no file yet: choose where to save it (Map ▸ Save map as…).</source>
        <translation>这张地图还没有文件：请选择保存位置（地图 ▸ 地图另存为…）。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>There is no map to save: no robot is being mapped.</source>
        <translation>没有可保存的地图：当前没有机器人在建图。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is a map_server map, localized on and unchanged: there is nothing to save.</source>
        <translation>%1 是 map_server 地图，只用于定位且没有改动：无需保存。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Cannot switch to %1 now: there is no map for it.</source>
        <translation>现在无法切换到 %1：没有可用的地图。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Could not save the map: %1</source>
        <translation>无法保存地图：%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The map was saved, but not its places and zones: %1</source>
        <translation>地图已保存，但它的地点和区域没能保存：%1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The map was saved, but its map_server copy lacks the map edits: %1</source>
        <translation>地图已保存，但其 map_server 副本缺少地图修改：%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Could not localize on the current map: %1</source>
        <translation>无法在当前地图上定位：%1</translation>
    </message>
    <message>
        <location filename="../gui/console_controller.cc" line="+63"/>
        <source>there is no map to put the masks on</source>
        <translation>没有可以放置掩膜的地图</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Could not export the masks: %1</source>
        <translation>无法导出掩膜：%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>There is no 3D map to export yet: the camera has not seen the room.</source>
        <translation>还没有可导出的三维地图：摄像头还没有看到房间。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not export the 3D map: %1</source>
        <translation>无法导出三维地图：%1</translation>
    </message>
    <message>
        <location filename="../gui/console_controller_maps.cc" line="-228"/>
        <source>the console is in Localization mode, which only finds the robot&apos;s place: switch to Navigation to send it</source>
        <translation>控制台处于定位模式，只确定机器人的位置：请切换到导航模式再派它出发</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Cannot switch to Navigation now: there is no map for it.</source>
        <translation>现在无法切换到导航：没有可用的地图。</translation>
    </message>
</context>
<context>
    <name>Detections</name>
    <message>
        <location filename="../gui/detection_markers.cc" line="+14"/>
        <source>child</source>
        <translation>儿童</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>person</source>
        <translation>人</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>chair</source>
        <translation>椅子</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>table</source>
        <translation>桌子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>toy</source>
        <translation>玩具</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>shelf</source>
        <translation>架子</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../gui/main_window.cc" line="+69"/>
        <source>Classmate console</source>
        <translation>Classmate 控制台</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>STOP</source>
        <translation>急停</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the robot at once (Space). It stays stopped until you release it.</source>
        <translation>立即让机器人停下 (Space)。在你解除急停之前，它会一直停着。</translation>
    </message>
    <message>
        <location line="+143"/>
        <source>Map saved to %1 (and for ROS map_server %2)</source>
        <translation>地图已保存到 %1（ROS map_server 版本：%2）</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Robot %1 (%2): %3</source>
        <translation>机器人 %1（%2）：%3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Places and zones</source>
        <translation>地点和区域</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>SLAM: starting</source>
        <translation>SLAM：正在启动</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Camera</source>
        <translation>摄像头</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>no world loaded</source>
        <translation>未加载世界</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 — %2 m × %3 m, %4 children</source>
        <translation>%1 — %2 m × %3 m，%4 名儿童</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open world...</source>
        <translation>打开世界(&amp;O)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open world</source>
        <translation>打开世界</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Worlds (*.yaml)</source>
        <translation>世界文件 (*.yaml)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Connect to robot…</source>
        <translation>连接机器人(&amp;C)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A robot on the network, or the built-in simulated robot</source>
        <translation>网络上的机器人，或内置模拟机器人</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save &amp;screenshot...</source>
        <translation>保存截图(&amp;S)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reset views</source>
        <translation>重置视图(&amp;R)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Ground truth overlay</source>
        <translation>真值叠加(&amp;G)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The world file&apos;s floor plan, children and places over the SLAM map (simulated robots)</source>
        <translation>在 SLAM 地图上叠加显示世界文件中的平面图、儿童和地点（仿真机器人）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ctrl+G</source>
        <translation>Ctrl+G</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Detections in 3D and on the camera</source>
        <translation>三维视图和相机中的检测结果(&amp;D)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Perception&apos;s obstacles as labelled boxes in the 3D view, and the detector&apos;s boxes on the camera image</source>
        <translation>感知到的障碍物在三维视图中显示为带标签的方框，检测器的方框显示在相机图像上</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Lay&amp;out</source>
        <translation>布局(&amp;O)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Teacher</source>
        <translation>教师(&amp;T)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The map, the places and the big buttons</source>
        <translation>地图、地点和大按钮</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Engineer</source>
        <translation>工程师(&amp;E)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Every view: the 3D point cloud, the camera, the SLAM statistics</source>
        <translation>所有视图：3D 点云、摄像头、SLAM 统计</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Map la&amp;yers</source>
        <translation>地图图层(&amp;Y)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SLAM map</source>
        <translation>SLAM 地图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trajectory</source>
        <translation>轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Laser scan</source>
        <translation>激光扫描</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Camera obstacles</source>
        <translation>摄像头看到的障碍物</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detected obstacles and children</source>
        <translation>检测到的障碍物和儿童</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>World</source>
        <translation>世界</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>World: </source>
        <translation>世界：</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Open the world %1</source>
        <translation>打开世界 %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Connect to another robot</source>
        <translation>连接另一台机器人</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Places and zones kept for recovery could not be read (%1); the file is kept as %2.</source>
        <translation>为恢复而保留的地点和区域无法读取（%1）；该文件已另存为 %2。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>a map that was not saved</source>
        <translation>一张未保存的地图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recover your changes?</source>
        <translation>恢复你的更改吗？</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The console closed before these changes were saved: %1 places and %2 zones or walls, drawn on %3 (%4). Recover them?</source>
        <translation>控制台在保存这些更改之前关闭了：%1 个地点和 %2 个区域或虚拟墙，画在 %3 上（%4）。要恢复它们吗？</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Recover</source>
        <translation>恢复</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Discard</source>
        <translation>放弃</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not recover the places and zones: %1</source>
        <translation>无法恢复地点和区域：%1</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Save screenshot</source>
        <translation>保存截图</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PNG images (*.png)</source>
        <translation>PNG 图片 (*.png)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Could not save the screenshot: %1</source>
        <translation>无法保存截图：%1</translation>
    </message>
    <message>
        <location line="-208"/>
        <source>3D &amp;map from the camera</source>
        <translation>摄像头三维地图(&amp;M)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The room&apos;s colour point cloud, built from the robot&apos;s camera, in the 3D view</source>
        <translation>在三维视图中显示由机器人摄像头构建的房间彩色点云</translation>
    </message>
</context>
<context>
    <name>MapMenu</name>
    <message>
        <location filename="../gui/map_menu.cc" line="+16"/>
        <source>&amp;Map</source>
        <translation>地图(&amp;M)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New map</source>
        <translation>新建地图(&amp;N)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start a new map</source>
        <translation>新建一张地图</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open map…</source>
        <translation>打开地图(&amp;O)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Recent maps</source>
        <translation>最近的地图(&amp;R)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Save map</source>
        <translation>保存地图(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save map &amp;as…</source>
        <translation>地图另存为(&amp;A)…</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>%1? The map, its places or its zones have changes that are not saved.</source>
        <translation>%1？地图、地点或区域还有未保存的更改。</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+8"/>
        <source>Open map</source>
        <translation>打开地图</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Maps (*.cmap *.yaml);;Classmate maps (*.cmap);;ROS map_server maps (*.yaml)</source>
        <translation>地图 (*.cmap *.yaml);;Classmate 地图 (*.cmap);;ROS map_server 地图 (*.yaml)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>What should the robot do on %1?</source>
        <translation>机器人要在 %1 上做什么？</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Localize on this map</source>
        <translation>在这张地图上定位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Continue mapping</source>
        <translation>继续建图</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Open %1</source>
        <translation>打开 %1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Save map as</source>
        <translation>地图另存为</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Classmate maps (*.cmap)</source>
        <translation>Classmate 地图 (*.cmap)</translation>
    </message>
    <message>
        <location line="-119"/>
        <source>Export &amp;masks…</source>
        <translation>导出掩膜(&amp;M)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Write the no-go and slow zones as Nav2 keepout and speed masks (also done on every save)</source>
        <translation>将禁行区和慢行区写成 Nav2 禁入和限速掩膜（每次保存时也会写出）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Write the camera&apos;s 3D map of the room as a PLY point cloud</source>
        <translation>将摄像头的房间三维地图写成 PLY 点云</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Export masks</source>
        <translation>导出掩膜</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Nav2 filter masks (*_keepout.yaml)</source>
        <translation>Nav2 过滤掩膜 (*_keepout.yaml)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Export 3D map</source>
        <translation>导出三维地图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point clouds (*.ply)</source>
        <translation>点云 (*.ply)</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Going places and localizing keep the map as it is; continuing mapping extends it.</source>
        <translation>去各个地点和定位都会保持地图不变；继续建图会扩展地图。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Going places and localizing keep the map as it is.</source>
        <translation>去各个地点和定位都会保持地图不变。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Go places on this map</source>
        <translation>在这张地图上去各个地点</translation>
    </message>
    <message>
        <location line="-85"/>
        <source>Export &amp;3D map…</source>
        <translation>导出三维地图(&amp;3)…</translation>
    </message>
</context>
<context>
    <name>MapSession</name>
    <message>
        <location filename="../gui/map_session.cc" line="+29"/>
        <source>the current map</source>
        <translation>当前地图</translation>
    </message>
</context>
<context>
    <name>ModeToolbar</name>
    <message>
        <location filename="../gui/mode_toolbar.cc" line="+20"/>
        <source>Mode</source>
        <translation>模式</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mapping</source>
        <translation>建图</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Localization</source>
        <translation>定位</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Continue mapping</source>
        <translation>继续建图</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+26"/>
        <source>Start a new map</source>
        <translation>新建一张地图</translation>
    </message>
    <message>
        <location line="-21"/>
        <source>Extend the map localized on (a Classmate map, .cmap)</source>
        <translation>扩展正在用于定位的地图（须为 Classmate 地图，.cmap）</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Navigation</source>
        <translation>导航</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Localize on the map opened, or on the map being built (exported now); the map stays as it is and the robot is not sent anywhere</source>
        <translation>在打开的地图或正在构建的地图（立即导出）上定位；地图保持不变，机器人不会被派往任何地方</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Send the robot to places on the map opened, or on the map being built (exported now), once it has found where it is</source>
        <translation>机器人确定自己的位置后，在打开的地图或正在构建的地图（立即导出）上把它派往各个地点</translation>
    </message>
</context>
<context>
    <name>NavigationSession</name>
    <message>
        <location filename="../gui/navigation_session.cc" line="+108"/>
        <source>e-stop: %1</source>
        <translation>急停：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>protective stop: something stayed too close for %1 s</source>
        <translation>保护性停车：有东西离得太近，持续了 %1 s</translation>
    </message>
    <message>
        <location line="-33"/>
        <source>the robot lost its place on the map</source>
        <translation>机器人在地图上迷失了位置</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>the robot has not found its place on the map yet</source>
        <translation>机器人还没有在地图上找到自己的位置</translation>
    </message>
</context>
<context>
    <name>NavigationToolbar</name>
    <message>
        <location filename="../gui/navigation_toolbar.cc" line="+12"/>
        <source>Navigation</source>
        <translation>导航</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Go to</source>
        <translation>前往</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Send the robot somewhere (G): click on the map where it should go, drag to choose which way it faces</source>
        <translation>让机器人去某个地方 (G)：在地图上点击要去的位置，拖动可选择它朝向哪边</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel the robot&apos;s trip (Esc); it stops where it is</source>
        <translation>取消机器人的行程 (Esc)；它会停在原地</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+58"/>
        <source>No trip</source>
        <translation>没有行程</translation>
    </message>
    <message>
        <location line="-29"/>
        <location line="+15"/>
        <source>no robot is connected</source>
        <translation>未连接机器人</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Leaving a no-go zone first</source>
        <translation>正在先离开禁行区</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Finding a way (%1)</source>
        <translation>正在找路（%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>On the way: %1 m to go</source>
        <translation>正在前往：还剩 %1 m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Arrived</source>
        <translation>已到达</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trip cancelled</source>
        <translation>行程已取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot get there: %1</source>
        <translation>无法到达：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot go there: %1</source>
        <translation>不能去那里：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stopped: %1</source>
        <translation>已停止：%1</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../gui/robot_link.cc" line="+13"/>
        <source>idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>driving</source>
        <translation>行驶中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>protective stop</source>
        <translation>保护性停车</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>e-stop</source>
        <translation>急停</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>replay</source>
        <translation>回放</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no command in time (watchdog)</source>
        <translation>未及时收到指令（看门狗）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>obstacle %1 m behind, %2 m needed</source>
        <translation>后方 %1 m 处有障碍物，需要 %2 m</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>obstacle %1 m ahead, %2 m needed</source>
        <translation>前方 %1 m 处有障碍物，需要 %2 m</translation>
    </message>
</context>
<context>
    <name>RobotToolbar</name>
    <message>
        <location filename="../gui/robot_toolbar.cc" line="+11"/>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Release stop</source>
        <translation>解除急停</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Take control</source>
        <translation>接管控制</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Give up control</source>
        <translation>交出控制</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Link %1: %2</source>
        <translation>连接 %1：%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Robot: %1, %2 m/s, battery %3 %</source>
        <translation>机器人：%1，%2 m/s，电量 %3 %</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> — STOPPED: %1</source>
        <translation> — 已急停：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> — %1</source>
        <translation> — %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> — you drive (arrow keys)</source>
        <translation> — 由你控制（方向键）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> — another console drives</source>
        <translation> — 另一台控制台在控制</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> — nobody drives</source>
        <translation> — 无人控制</translation>
    </message>
</context>
<context>
    <name>SafetyBanner</name>
    <message>
        <location filename="../gui/safety_banner.cc" line="+42"/>
        <source>The robot is stopped (emergency stop: %1). Press &quot;Release stop&quot; when it is safe to drive again.</source>
        <translation>机器人已停下（急停：%1）。确认安全后，请按“解除急停”再继续行驶。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The connection to the robot is lost. It stops by itself; reconnecting…</source>
        <translation>与机器人的连接已断开。机器人会自行停下；正在重新连接…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The connection to the robot is lost (%1). It stops by itself; reconnecting…</source>
        <translation>与机器人的连接已断开（%1）。机器人会自行停下；正在重新连接…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The robot braked for something close in its way.</source>
        <translation>机器人因前方近处有东西而刹车了。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot braked for something close in its way: %1.</source>
        <translation>机器人因前方近处有东西而刹车了：%1。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The robot&apos;s battery is low (%1 %). Send it to its dock soon.</source>
        <translation>机器人电量低（%1 %）。请尽快让它回到充电座。</translation>
    </message>
</context>
<context>
    <name>SiteAutosave</name>
    <message>
        <location filename="../gui/site_autosave.cc" line="+39"/>
        <source>Recover unsaved places and zones</source>
        <translation>恢复未保存的地点和区域</translation>
    </message>
</context>
<context>
    <name>SiteDocument</name>
    <message>
        <location filename="../gui/site_document.cc" line="+118"/>
        <source>No-go zone %1</source>
        <translation>禁行区 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add no-go zone</source>
        <translation>添加禁行区</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Slow zone %1</source>
        <translation>减速区 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add slow zone</source>
        <translation>添加减速区</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Virtual wall %1</source>
        <translation>虚拟墙 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add virtual wall</source>
        <translation>添加虚拟墙</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>a place needs a name</source>
        <translation>地点需要一个名称</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add place %1</source>
        <translation>添加地点 %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Erase on the map</source>
        <translation>在地图上擦除</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw a wall</source>
        <translation>画一面墙</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint a wall</source>
        <translation>涂画墙</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mark as unexplored</source>
        <translation>标为未探索</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+9"/>
        <location line="+13"/>
        <source>there is no such item</source>
        <translation>没有这一项</translation>
    </message>
    <message>
        <location line="-21"/>
        <source>the name is empty</source>
        <translation>名称为空</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Rename to %1</source>
        <translation>重命名为 %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Delete %1</source>
        <translation>删除 %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>there is no such corner</source>
        <translation>没有这个角点</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Move %1</source>
        <translation>移动 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>not a slow zone</source>
        <translation>不是减速区</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Set the speed of %1</source>
        <translation>设置 %1 的速度</translation>
    </message>
    <message>
        <location line="+106"/>
        <source>there is no map to put the masks on</source>
        <translation>没有可以放置掩膜的地图</translation>
    </message>
</context>
<context>
    <name>SitePanel</name>
    <message>
        <location filename="../gui/site_panel.cc" line="+26"/>
        <source>Go to</source>
        <translation>前往</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Send the robot to the place selected</source>
        <translation>让机器人前往选中的地点</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+49"/>
        <source>Rename</source>
        <translation>重命名</translation>
    </message>
    <message>
        <location line="-48"/>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete the place or zone selected (Del)</source>
        <translation>删除选中的地点或区域 (Del)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed…</source>
        <translation>速度…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How fast the robot may drive in the slow zone selected</source>
        <translation>设置机器人在选中的减速区里最快能开多快</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Route</source>
        <translation>路线</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Visit the places selected (Ctrl+click them in order), once</source>
        <translation>依次去一遍所选的地点（按顺序 Ctrl+单击选择）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Patrol</source>
        <translation>巡逻</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Go round the places selected (Ctrl+click them in order) until cancelled</source>
        <translation>在所选的地点之间循环巡逻（按顺序 Ctrl+单击选择），直到取消</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>New name:</source>
        <translation>新名称：</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Slow zone</source>
        <translation>减速区</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Top speed in the zone (m/s):</source>
        <translation>区域内最高速度 (m/s)：</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Place: %1</source>
        <translation>地点：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No-go: %1</source>
        <translation>禁行区：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Slow (%1 m/s): %2</source>
        <translation>减速区（%1 m/s）：%2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wall: %1</source>
        <translation>虚拟墙：%1</translation>
    </message>
</context>
<context>
    <name>SiteTool</name>
    <message>
        <location filename="../gui/site_tool.cc" line="+131"/>
        <source>Drag from one end of the wall to the other.</source>
        <translation>请从墙的一端拖到另一端。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Drag from one corner of the zone to the opposite one.</source>
        <translation>从区域的一个角拖到对角。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A zone needs at least three corners.</source>
        <translation>区域至少需要三个角点。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>A virtual wall needs at least two points.</source>
        <translation>虚拟墙至少需要两个点。</translation>
    </message>
</context>
<context>
    <name>SiteToolbar</name>
    <message>
        <location filename="../gui/site_toolbar.cc" line="+14"/>
        <source>Places and zones</source>
        <translation>地点和区域</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Place</source>
        <translation>地点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Name a place (P): click on the map where it is, then type its name</source>
        <translation>标记地点 (P)：在地图上点击它所在的位置，然后输入名称</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No-go zone</source>
        <translation>禁行区</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close off an area (N): click its corners; click the first corner again, or press Return, to finish</source>
        <translation>划出禁行区 (N)：依次点击各个角；再次点击第一个角或按 Return 完成</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No-go box</source>
        <translation>矩形禁行区</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close off a rectangle (Shift+N): drag from one corner to the opposite one</source>
        <translation>划出矩形禁行区 (Shift+N)：从一个角拖到对角</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slow zone</source>
        <translation>减速区</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An area where the robot drives slowly (L): click its corners, Return to finish</source>
        <translation>机器人要慢速行驶的区域 (L)：依次点击各个角，按 Return 完成</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Virtual wall</source>
        <translation>虚拟墙</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A line the robot never crosses (W): click its points; click the last one again, or Return, to finish</source>
        <translation>机器人绝不会越过的线 (W)：依次点击各个点；再次点击最后一个点或按 Return 完成</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move corners</source>
        <translation>移动角点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag a corner of a zone or wall, or a place, to move it (E)</source>
        <translation>拖动区域或虚拟墙的角点，或拖动地点，即可移动 (E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eraser</source>
        <translation>橡皮擦</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tidy the map (X): drag over specks and ghosts to make them free floor</source>
        <translation>整理地图 (X)：在杂点和残影上拖动，把它们变成空地</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wall brush</source>
        <translation>墙刷</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paint walls into the map (B): drag where a wall is missing</source>
        <translation>在地图上涂画墙 (B)：在缺墙的地方拖动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Straight wall</source>
        <translation>直墙</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw a straight wall into the map (Shift+W): drag from one end to the other</source>
        <translation>在地图上画一面直墙 (Shift+W)：从一端拖到另一端</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Finish shape</source>
        <translation>完成绘制</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Finish the zone or wall being drawn (Return)</source>
        <translation>完成正在绘制的区域或虚拟墙 (Return)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove last corner</source>
        <translation>删除上一个角点</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Undo the last change to places, zones or walls (Ctrl+Z)</source>
        <translation>撤销对地点、区域或虚拟墙的上一次更改 (Ctrl+Z)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Redo what was undone (Ctrl+Shift+Z)</source>
        <translation>重做刚才撤销的操作 (Ctrl+Shift+Z)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>New place</source>
        <translation>新地点</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Name of the place (e.g. reading corner):</source>
        <translation>地点名称（例如：阅读角）：</translation>
    </message>
</context>
<context>
    <name>SlamStatus</name>
    <message>
        <location filename="../gui/slam_status.cc" line="+27"/>
        <source>initializing: looking for the robot on the map</source>
        <translation>初始化中：正在地图上寻找机器人</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>tracking</source>
        <translation>跟踪中</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>lost: searching the whole map for the robot</source>
        <translation>丢失：正在整张地图上寻找机器人</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Localizing on %1 — waiting for the first scan</source>
        <translation>在 %1 上定位 — 等待第一帧扫描</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Continuing %1 — waiting for the first scan</source>
        <translation>继续建图 %1 — 等待第一帧扫描</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Localizing on %1 — %2</source>
        <translation>在 %1 上定位 — %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> · 1 relocalization</source>
        <translation> · 1 次重定位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · %1 relocalizations</source>
        <translation> · %1 次重定位</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> · laser + camera: %1 of %2 landmarks matched</source>
        <translation> · 激光 + 相机：%2 个地标中匹配了 %1 个</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mapping — </source>
        <translation>建图中 — </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Continuing %1 — </source>
        <translation>继续建图 %1 — </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>lost: the scans match nothing, on odometry · </source>
        <translation>丢失：扫描无法匹配，暂用里程计 · </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>1 loop closure</source>
        <translation>1 次回环闭合</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 loop closures</source>
        <translation>%1 次回环闭合</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> · 1 node</source>
        <translation> · 1 个节点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · %1 nodes</source>
        <translation> · %1 个节点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · 1 new node</source>
        <translation> · 1 个新节点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · %1 new nodes</source>
        <translation> · %1 个新节点</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> · 1 camera link</source>
        <translation> · 1 条相机约束</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · %1 camera links</source>
        <translation> · %1 条相机约束</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> · %1 scans/s</source>
        <translation> · %1 帧扫描/s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> · latency %1 ms (p99 %2 ms)</source>
        <translation> · 延迟 %1 ms（p99 %2 ms）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Map: opening…</source>
        <translation>地图：正在打开…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Map: saving…</source>
        <translation>地图：正在保存…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Map: exporting the current map to localize on it…</source>
        <translation>地图：正在导出当前地图以便在其上定位…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Map: not saved</source>
        <translation>地图：未保存</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Map: %1, unsaved changes</source>
        <translation>地图：%1，有未保存的更改</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Map: saved to %1</source>
        <translation>地图：已保存到 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Map: %1</source>
        <translation>地图：%1</translation>
    </message>
</context>
</TS>
