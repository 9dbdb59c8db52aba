<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>, comma</source>
        <translation>, 逗号</translation>
    </message>
    <message>
        <source>; semicolon</source>
        <translation>; 分号</translation>
    </message>
    <message>
        <source>tab</source>
        <translation>制表符</translation>
    </message>
    <message>
        <source>| bar</source>
        <translation>| 竖线</translation>
    </message>
    <message>
        <source>space</source>
        <translation>空格</translation>
    </message>
    <message>
        <source>white space (runs of blanks, tabs)</source>
        <translation>空白（连续的空格、制表符）</translation>
    </message>
    <message>
        <source>. point</source>
        <translation>. 点</translation>
    </message>
    <message>
        <source>Lines before the data, not read; after them, lines starting with # are comments</source>
        <translation>数据之前的行，不读取；其后以 # 开头的行为注释</translation>
    </message>
    <message>
        <source>Delimiter</source>
        <translation>分隔符</translation>
    </message>
    <message>
        <source>Decimal mark</source>
        <translation>小数点</translation>
    </message>
    <message>
        <source>Header lines</source>
        <translation>文件头行数</translation>
    </message>
    <message>
        <source>time stamp column</source>
        <translation>时间戳列</translation>
    </message>
    <message>
        <source>sample counter</source>
        <translation>采样计数器</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <source>t = counter / rate</source>
        <translation>t = 计数 / 速率</translation>
    </message>
    <message>
        <source>Time from</source>
        <translation>时间来源</translation>
    </message>
    <message>
        <source>Column, unit</source>
        <translation>列、单位</translation>
    </message>
    <message>
        <source>Counter rate (Hz)</source>
        <translation>计数频率 (Hz)</translation>
    </message>
    <message>
        <source>rate</source>
        <translation>角速率</translation>
    </message>
    <message>
        <source>increment</source>
        <translation>增量</translation>
    </message>
    <message>
        <source>rate: the mean over the interval that ends at the time stamp</source>
        <translation>角速率：截至该时间戳的区间内的平均值</translation>
    </message>
    <message>
        <source>arcsec per pulse</source>
        <translation>角秒/脉冲</translation>
    </message>
    <message>
        <source>m/s per pulse</source>
        <translation>m/s/脉冲</translation>
    </message>
    <message>
        <source>Kind, unit</source>
        <translation>类型、单位</translation>
    </message>
    <message>
        <source>Pulse size</source>
        <translation>脉冲当量</translation>
    </message>
    <message>
        <source>Columns x, y, z</source>
        <translation>x、y、z 列</translation>
    </message>
    <message>
        <source>counts per revolution</source>
        <translation>每转计数</translation>
    </message>
    <message>
        <source>Angle unit</source>
        <translation>角度单位</translation>
    </message>
    <message>
        <source>Counts per rev</source>
        <translation>每转计数</translation>
    </message>
    <message>
        <source>Columns outer, inner</source>
        <translation>外框、内框列</translation>
    </message>
    <message>
        <source>time since the first sample (s)</source>
        <translation>自首个采样起的时间 (s)</translation>
    </message>
    <message>
        <source>every parameter is excited</source>
        <translation>所有参数均被激励</translation>
    </message>
    <message>
        <source>not excited: %1</source>
        <translation>未被激励：%1</translation>
    </message>
    <message>
        <source>no coupled pairs</source>
        <translation>无耦合参数对</translation>
    </message>
    <message>
        <source>coupled: %1</source>
        <translation>耦合：%1</translation>
    </message>
    <message>
        <source>Predicted calibration 1-sigma: at most %1 % of the default limits (%2)</source>
        <translation>预测标定 1σ：最大为默认限值的 %1 %（%2）</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>The column of the IMU temperature, from 1; none: the log has none</source>
        <translation>IMU 温度所在的列，从 1 起；无：日志中没有温度</translation>
    </message>
    <message>
        <source>C: degrees Celsius, K: kelvin, F: degrees Fahrenheit</source>
        <translation>C：摄氏度，K：开尔文，F：华氏度</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Gyros</source>
        <translation>陀螺</translation>
    </message>
    <message>
        <source>Accelerometers</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <source>averaging time τ (s)</source>
        <translation>相关时间 τ (s)</translation>
    </message>
    <message>
        <source>Allan deviation (deg/h)</source>
        <translation>Allan 标准差 (deg/h)</translation>
    </message>
    <message>
        <source>Allan deviation (ug)</source>
        <translation>Allan 标准差 (ug)</translation>
    </message>
    <message>
        <source>fit %1</source>
        <translation>拟合 %1</translation>
    </message>
    <message>
        <source>Biases</source>
        <translation>零偏</translation>
    </message>
    <message>
        <source>Gyro bias (deg/h)</source>
        <translation>陀螺零偏 (deg/h)</translation>
    </message>
    <message>
        <source>Accelerometer bias (ug)</source>
        <translation>加速度计零偏 (ug)</translation>
    </message>
    <message>
        <source>Scale factors</source>
        <translation>标度因数</translation>
    </message>
    <message>
        <source>Gyro scale factor (ppm)</source>
        <translation>陀螺标度因数 (ppm)</translation>
    </message>
    <message>
        <source>Accelerometer scale factor (ppm)</source>
        <translation>加速度计标度因数 (ppm)</translation>
    </message>
    <message>
        <source>Misalignments</source>
        <translation>安装误差</translation>
    </message>
    <message>
        <source>Gyro misalignment (arcsec)</source>
        <translation>陀螺安装误差 (arcsec)</translation>
    </message>
    <message>
        <source>Accelerometer misalignment (arcsec)</source>
        <translation>加速度计安装误差 (arcsec)</translation>
    </message>
    <message>
        <source>Lever arms and quadratic terms</source>
        <translation>杆臂与二次项</translation>
    </message>
    <message>
        <source>Accelerometer quadratic term (ug/g^2)</source>
        <translation>加速度计二次项系数 (ug/g^2)</translation>
    </message>
    <message>
        <source>Inner lever arm (mm)</source>
        <translation>内框杆臂 (mm)</translation>
    </message>
    <message>
        <source>Outer lever arm (mm)</source>
        <translation>外框杆臂 (mm)</translation>
    </message>
    <message>
        <source>data time (s)</source>
        <translation>数据时间 (s)</translation>
    </message>
    <message>
        <source>error (%1)</source>
        <translation>误差 (%1)</translation>
    </message>
    <message>
        <source>Bias instability</source>
        <translation>零偏不稳定性</translation>
    </message>
    <message>
        <source>Quantization</source>
        <translation>量化噪声</translation>
    </message>
    <message>
        <source>Rate random walk</source>
        <translation>角速率随机游走</translation>
    </message>
    <message>
        <source>Accel. random walk</source>
        <translation>加速度随机游走</translation>
    </message>
    <message>
        <source>the default</source>
        <translation>默认值</translation>
    </message>
    <message>
        <source>identified from the data</source>
        <translation>由数据辨识</translation>
    </message>
    <message>
        <source>declared by the unit</source>
        <translation>产品声明值</translation>
    </message>
    <message>
        <source>from the settings</source>
        <translation>来自设置</translation>
    </message>
    <message>
        <source>yyyy-MM-dd HH:mm:ss &apos;UTC&apos;</source>
        <comment>date format (QDateTime)</comment>
        <translation>yyyy年M月d日 HH:mm:ss &apos;(UTC)&apos;</translation>
    </message>
    <message>
        <source>IMU calibration acceptance report</source>
        <translation>IMU 标定验收报告</translation>
    </message>
    <message>
        <source>Unit %1</source>
        <translation>产品 %1</translation>
    </message>
    <message>
        <source>%1 · generated %2</source>
        <translation>%1 · 生成于 %2</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>第 %1 页，共 %2 页</translation>
    </message>
    <message>
        <source>%1 s (%2:%3:%4)</source>
        <translation>%1 s（%2:%3:%4）</translation>
    </message>
    <message>
        <source>%1° %2, %3° %4, height %5 m</source>
        <translation>%1° %2，%3° %4，高度 %5 m</translation>
    </message>
    <message>
        <source>ACCEPTED</source>
        <translation>验收合格</translation>
    </message>
    <message>
        <source>REJECTED</source>
        <translation>验收不合格</translation>
    </message>
    <message>
        <source>Overall verdict: </source>
        <translation>总体结论：</translation>
    </message>
    <message>
        <source>All %1 parameters within the acceptance limits.</source>
        <translation>全部 %1 个参数均在验收限值内。</translation>
    </message>
    <message>
        <source>%1 of %2 parameters outside the acceptance limits (rows marked FAIL).</source>
        <translation>%2 个参数中有 %1 个超出验收限值（标为“不合格”的行）。</translation>
    </message>
    <message>
        <source>Limits: </source>
        <translation>限值：</translation>
    </message>
    <message>
        <source>
Change against the active set of session %1</source>
        <translation>
变化量相对于第 %1 次会话的当前有效参数组</translation>
    </message>
    <message>
        <source>
No previous active parameter set to compare</source>
        <translation>
无可比较的原有效参数组</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>会话</translation>
    </message>
    <message>
        <source>Log SHA-256</source>
        <translation>日志 SHA-256</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>Unit serial</source>
        <translation>产品编号</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Date and time</source>
        <translation>日期与时间</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>软件</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>地点</translation>
    </message>
    <message>
        <source>Log file</source>
        <translation>日志文件</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>采样率</translation>
    </message>
    <message>
        <source>Scheme</source>
        <translation>标定方案</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>档案</translation>
    </message>
    <message>
        <source>session %1</source>
        <translation>第 %1 次会话</translation>
    </message>
    <message>
        <source>not archived</source>
        <translation>未归档</translation>
    </message>
    <message>
        <source>Rotation path: </source>
        <translation>转位方案：</translation>
    </message>
    <message>
        <source>Rotation path (continued)</source>
        <translation>转位方案（续）</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>步</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>开始 (s)</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation>角度 (°)</translation>
    </message>
    <message>
        <source>Rate (°/s)</source>
        <translation>角速率 (°/s)</translation>
    </message>
    <message>
        <source>Accel. (°/s²)</source>
        <translation>角加速度 (°/s²)</translation>
    </message>
    <message>
        <source>Motion (s)</source>
        <translation>转动 (s)</translation>
    </message>
    <message>
        <source>Attitude after</source>
        <translation>转位后姿态</translation>
    </message>
    <message>
        <source>start</source>
        <translation>初始</translation>
    </message>
    <message>
        <source>inner</source>
        <translation>内框</translation>
    </message>
    <message>
        <source>outer</source>
        <translation>外框</translation>
    </message>
    <message>
        <source>Session end %1 s. Attitude: where the IMU x, y, z axes point (E W N S U D), base aligned with East-North-Up.</source>
        <translation>会话结束于 %1 s。姿态：IMU 的 x、y、z 轴所指方向（E W N S U D，即东西北南天地），基座与东北天坐标系对齐。</translation>
    </message>
    <message>
        <source>Filter diagnostics</source>
        <translation>滤波器诊断</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>遍次</translation>
    </message>
    <message>
        <source>Round</source>
        <translation>轮次</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>方向</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>量测数</translation>
    </message>
    <message>
        <source>Mean NIS (6 rows)</source>
        <translation>平均 NIS（6 行）</translation>
    </message>
    <message>
        <source>Velocity rows</source>
        <translation>速度行</translation>
    </message>
    <message>
        <source>Position rows</source>
        <translation>位置行</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>正向</translation>
    </message>
    <message>
        <source>reverse</source>
        <translation>逆向</translation>
    </message>
    <message>
        <source>Normalised innovation squared of the 6 measurement rows (velocity and position of the rotation centre) and, per row, z²/S: a consistent filter reads at most 1 per row. It reads well under 1 while the measurement noise is sized for a real base&apos;s vibration, as the defaults are (1 mm/s, 1 cm); sized down until a still base reads 1, the sigma becomes optimistic (docs/accuracy.md). Above 1.5 per row on average the sigma is not accepted. Alignment heading 1-sigma: %1°.</source>
        <translation>6 个量测行（转动中心的速度和位置）的归一化新息平方（NIS），以及每行的 z²/S：一致的滤波器每行不超过 1。量测噪声按实际基座振动设定时（默认值 1 mm/s、1 cm），该值远小于 1；若将其调小直到静止基座读数为 1，则 σ 会偏于乐观（docs/accuracy.md）。每行平均值超过 1.5 时不认可该 σ。对准航向 1σ：%1°。</translation>
    </message>
    <message>
        <source>
Warning: </source>
        <translation>
警告：</translation>
    </message>
    <message>
        <source>Sensor noise</source>
        <translation>传感器噪声</translation>
    </message>
    <message>
        <source>The filter used ARW %1 deg/√h (%2) and VRW %3 ug/√Hz (%4). </source>
        <translation>滤波器采用的角度随机游走 ARW 为 %1 deg/√h（%2），速度随机游走 VRW 为 %3 ug/√Hz（%4）。</translation>
    </message>
    <message numerus="yes">
        <source>The data&apos;s %n static dwell(s), %1 s in all, show the terms below (overlapping Allan deviation, IEEE Std 952 / 1293; ± 1-sigma, “&lt;” a term the curve does not show). </source>
        <translation>
            <numerusform>数据中的 %n 段静止时段（共 %1 s）给出下列各项（重叠 Allan 标准差，IEEE Std 952 / 1293；± 为 1σ，“&lt;”表示曲线未显示的项）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Consistency: the sigma agrees with the data.</source>
        <translation>一致性：σ 与数据相符。</translation>
    </message>
    <message>
        <source>Consistency: FAILED, the calibration is not accepted on its sigma:</source>
        <translation>一致性：不合格，该标定的 σ 不予认可：</translation>
    </message>
    <message>
        <source>White noise</source>
        <translation>白噪声</translation>
    </message>
    <message>
        <source>Allan deviation of each axis with 1-sigma bars; dashed: the fitted terms.</source>
        <translation>各轴的 Allan 标准差及 1σ 误差棒；虚线：拟合项。</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>Calibrated parameters</source>
        <translation>标定参数</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>1-sigma</source>
        <translation>1σ</translation>
    </message>
    <message>
        <source>Previous</source>
        <translation>原值</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>变化量</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>1-sigma: the filter covariance after the first complete pass. Change: estimate minus the unit&apos;s active parameter set before this session. Limit: σ maximum 1-sigma, |Δ| maximum change (user units of the row). FAIL σ: the 1-sigma exceeds its limit; FAIL Δ: the change exceeds its limit; the exceeding value is printed in bold red.</source>
        <translation>1σ：第一遍完整滤波后的滤波器协方差。变化量：估计值减去本次会话前该产品的有效参数组。限值：σ 为 1σ 的最大值，|Δ| 为变化量的最大值（单位同该行）。不合格 σ：1σ 超出其限值；不合格 Δ：变化量超出其限值；超限值以红色粗体显示。</translation>
    </message>
    <message>
        <source>Sign-off</source>
        <translation>签署</translation>
    </message>
    <message>
        <source>Calibrated by</source>
        <translation>标定人</translation>
    </message>
    <message>
        <source>Checked by (quality)</source>
        <translation>审核人（质量）</translation>
    </message>
    <message>
        <source>Released by</source>
        <translation>批准人</translation>
    </message>
    <message>
        <source>Name: </source>
        <translation>姓名：</translation>
    </message>
    <message>
        <source>Signature:</source>
        <translation>签名：</translation>
    </message>
    <message>
        <source>Date:</source>
        <translation>日期：</translation>
    </message>
    <message>
        <source>Figure %1. Convergence: %2</source>
        <translation>图 %1&#x3000;收敛过程：%2</translation>
    </message>
    <message>
        <source>Estimate and ±1-sigma band over data time; solid: forward pass, dotted: reverse pass (backtracking runs the reverse pass first, from the end of the data to its start).</source>
        <translation>估计值及 ±1σ 带随数据时间的变化；实线：正向滤波，点线：逆向滤波（回溯先进行逆向滤波，从数据末尾到开始）。</translation>
    </message>
    <message>
        <source>Gyro scale factor</source>
        <translation>陀螺标度因数</translation>
    </message>
    <message>
        <source>Gyro misalignment</source>
        <translation>陀螺安装误差</translation>
    </message>
    <message>
        <source>Gyro bias</source>
        <translation>陀螺零偏</translation>
    </message>
    <message>
        <source>Accelerometer scale factor</source>
        <translation>加速度计标度因数</translation>
    </message>
    <message>
        <source>Accelerometer misalignment</source>
        <translation>加速度计安装误差</translation>
    </message>
    <message>
        <source>Accelerometer quadratic term</source>
        <translation>加速度计二次项</translation>
    </message>
    <message>
        <source>Inner lever arm</source>
        <translation>内框杆臂</translation>
    </message>
    <message>
        <source>Accelerometer bias</source>
        <translation>加速度计零偏</translation>
    </message>
    <message>
        <source>Outer lever arm</source>
        <translation>外框杆臂</translation>
    </message>
    <message>
        <source>IMU calibration acceptance report, unit </source>
        <translation>IMU 标定验收报告，产品 </translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>With the parameters</source>
        <translation>补偿后</translation>
    </message>
    <message>
        <source>Uncompensated</source>
        <translation>未补偿</translation>
    </message>
    <message>
        <source>Radial error growth (nmi/h)</source>
        <translation>径向误差增长率 (nmi/h)</translation>
    </message>
    <message>
        <source>Noise-limited expectation, RMS (nmi/h)</source>
        <translation>噪声极限期望值，RMS (nmi/h)</translation>
    </message>
    <message>
        <source>Largest radial error (m)</source>
        <translation>最大径向误差 (m)</translation>
    </message>
    <message>
        <source>Largest radial error (nmi)</source>
        <translation>最大径向误差 (nmi)</translation>
    </message>
    <message>
        <source>Final radial error (m)</source>
        <translation>终点径向误差 (m)</translation>
    </message>
    <message>
        <source>Largest horizontal velocity error (m/s)</source>
        <translation>最大水平速度误差 (m/s)</translation>
    </message>
    <message>
        <source>Final heading error (arcsec)</source>
        <translation>终点航向误差 (arcsec)</translation>
    </message>
    <message>
        <source>Largest heading error (arcsec)</source>
        <translation>最大航向误差 (arcsec)</translation>
    </message>
    <message>
        <source>the base attitude the log declares</source>
        <translation>日志声明的基座姿态</translation>
    </message>
    <message>
        <source>the attitude after the alignment</source>
        <translation>对准后的姿态</translation>
    </message>
    <message>
        <source>Verification by free inertial navigation, unit </source>
        <translation>纯惯性导航验证，产品 </translation>
    </message>
    <message>
        <source>verification by free inertial navigation</source>
        <translation>纯惯性导航验证</translation>
    </message>
    <message>
        <source>Verification by free inertial navigation</source>
        <translation>纯惯性导航验证</translation>
    </message>
    <message>
        <source>Fine alignment on the initial static dwell, then free inertial navigation with rotation modulation</source>
        <translation>在初始静止段上精对准，随后进行带旋转调制的纯惯性导航</translation>
    </message>
    <message>
        <source>radial error growth %1 nmi/h, limit %2 nmi/h.</source>
        <translation>径向误差增长率 %1 nmi/h，限值 %2 nmi/h。</translation>
    </message>
    <message>
        <source>radial error growth %1 nmi/h; the limits set no drift limit.</source>
        <translation>径向误差增长率 %1 nmi/h；限值中未设定漂移限值。</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source> at </source>
        <translation>，采样率 </translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Alignment</source>
        <translation>对准</translation>
    </message>
    <message>
        <source>%1 s static; heading 1-sigma %2 arcsec, level %3 arcsec</source>
        <translation>静止 %1 s；航向 1σ %2 arcsec，水平 %3 arcsec</translation>
    </message>
    <message>
        <source>ARW %1 deg/√h (%2), VRW %3 ug/√Hz (%4), for the noise-limited expectation</source>
        <translation>ARW %1 deg/√h（%2），VRW %3 ug/√Hz（%4），用于噪声极限期望值</translation>
    </message>
    <message>
        <source>Figure 1. Radial position error of the rotation centre</source>
        <translation>图 1&#x3000;转动中心的径向位置误差</translation>
    </message>
    <message>
        <source>Figure 2. Heading error</source>
        <translation>图 2&#x3000;航向误差</translation>
    </message>
    <message>
        <source>time since the alignment (h)</source>
        <translation>对准后时间 (h)</translation>
    </message>
    <message>
        <source>radial error (m)</source>
        <translation>径向误差 (m)</translation>
    </message>
    <message>
        <source>with the parameters</source>
        <translation>补偿后</translation>
    </message>
    <message>
        <source>3× noise-limited RMS</source>
        <translation>3 倍噪声极限 RMS</translation>
    </message>
    <message>
        <source>uncompensated</source>
        <translation>未补偿</translation>
    </message>
    <message>
        <source>heading error (arcsec)</source>
        <translation>航向误差 (arcsec)</translation>
    </message>
    <message>
        <source>with the parameters (left axis)</source>
        <translation>补偿后（左轴）</translation>
    </message>
    <message>
        <source>uncompensated (right axis)</source>
        <translation>未补偿（右轴）</translation>
    </message>
    <message numerus="yes">
        <source>backtracking, %n round(s)</source>
        <translation>
            <numerusform>回溯，%n 轮</numerusform>
        </translation>
    </message>
    <message>
        <source>traditional (one forward pass)</source>
        <translation>传统（一次正向滤波）</translation>
    </message>
    <message>
        <source>Unit history, unit %1</source>
        <translation>产品 %1 的标定历史</translation>
    </message>
    <message>
        <source>unit history</source>
        <translation>标定历史</translation>
    </message>
    <message>
        <source>Unit history</source>
        <translation>标定历史</translation>
    </message>
    <message>
        <source>Unit %1: %2 session(s), %3 accepted, %4 to %5. Archive: %6</source>
        <translation>产品 %1：%2 次会话，%3 次验收合格，%4 至 %5。档案：%6</translation>
    </message>
    <message>
        <source>Repeatability over the accepted sessions</source>
        <translation>验收合格会话的重复性</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>Std. dev.</source>
        <translation>标准差</translation>
    </message>
    <message>
        <source>Mean 1σ</source>
        <translation>平均 1σ</translation>
    </message>
    <message>
        <source>Std. dev. / 1σ</source>
        <translation>标准差 / 1σ</translation>
    </message>
    <message>
        <source>accepted mean ± sd</source>
        <translation>合格均值 ± 标准差</translation>
    </message>
    <message>
        <source>accepted mean</source>
        <translation>合格均值</translation>
    </message>
    <message>
        <source>accepted ± 1σ</source>
        <translation>合格 ± 1σ</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>outlier</source>
        <translation>异常值</translation>
    </message>
    <message>
        <source>Dual-axis RINS self-calibration, Li et al. (Sensors 2022, 22, 5036), 40 states with the accelerometer delay</source>
        <translation>双轴旋转惯导系统自标定，Li 等（Sensors 2022, 22, 5036），含加速度计时间延迟的 40 维状态</translation>
    </message>
    <message>
        <source>the data show an effect the error model leaves out (model check, Sensor noise page).</source>
        <translation>数据显示误差模型未包含的效应（模型检验，见“传感器噪声”页）。</translation>
    </message>
    <message>
        <source>the sigma is not consistent with the data (Sensor noise page).</source>
        <translation>σ 与数据不一致（见“传感器噪声”页）。</translation>
    </message>
    <message>
        <source>Not accepted: %1</source>
        <translation>验收不合格：%1</translation>
    </message>
    <message>
        <source>%1 of %2 parameters outside the limits, and %3</source>
        <translation>%2 个参数中有 %1 个超出限值，且%3</translation>
    </message>
    <message>
        <source>Model check (the data against the error model): %1</source>
        <translation>模型检验（数据与误差模型的对照）：%1</translation>
    </message>
    <message>
        <source>not made: the model estimates the accelerometer delay and the bias drift</source>
        <translation>未进行：模型已估计加速度计时间延迟与零偏漂移</translation>
    </message>
    <message>
        <source>FAILED: the data show an accelerometer delay of %1 us (%2 sigma, bound %3) that the model leaves out (model.accel_delay &quot;off&quot;)</source>
        <translation>不通过：数据显示加速度计时间延迟 %1 us（%2σ，限值 %3），而模型未包含该项（model.accel_delay &quot;off&quot;）</translation>
    </message>
    <message>
        <source>FAILED: the biases drift during the session: chi2 %1 over the six biases (bound %2); %3 at the end differs from the constant-bias estimate by %4 %5 (%6 sigma)</source>
        <translation>不通过：零偏在标定过程中漂移：六个零偏的 chi2 为 %1（限值 %2）；%3 在结束时与常值零偏估计相差 %4 %5（%6σ）</translation>
    </message>
    <message>
        <source>bias drift chi2 %1 (bound %2), found: the biases estimated as random walks</source>
        <translation>零偏漂移 chi2 %1（限值 %2），已发现：零偏按随机游走估计</translation>
    </message>
    <message>
        <source>bias drift chi2 %1 (bound %2)</source>
        <translation>零偏漂移 chi2 %1（限值 %2）</translation>
    </message>
    <message>
        <source>accelerometer delay %1 us, %2 sigma (bound %3)</source>
        <translation>加速度计时间延迟 %1 us，%2σ（限值 %3）</translation>
    </message>
    <message>
        <source>passed: %1</source>
        <translation>通过：%1</translation>
    </message>
    <message>
        <source>heating</source>
        <translation>升温</translation>
    </message>
    <message>
        <source>cooling</source>
        <translation>降温</translation>
    </message>
    <message>
        <source>unknown</source>
        <comment>the direction of a session&apos;s temperature</comment>
        <translation>未知</translation>
    </message>
    <message>
        <source>… and %1 more.</source>
        <translation>……另有 %1 条。</translation>
    </message>
    <message>
        <source>Thermal model, unit %1</source>
        <translation>产品 %1 的温度模型</translation>
    </message>
    <message>
        <source>thermal model</source>
        <translation>温度模型</translation>
    </message>
    <message>
        <source>Thermal model</source>
        <translation>温度模型</translation>
    </message>
    <message>
        <source>Unit %1: %2 accepted session(s) from %3 to %4 °C (%5 heating, %6 cooling), reference %7 °C.</source>
        <translation>产品 %1：%2 次验收合格会话，温度 %3 至 %4 °C（升温 %5 次，降温 %6 次），参考温度 %7 °C。</translation>
    </message>
    <message numerus="yes">
        <source>%n accepted session(s) without a temperature left out.</source>
        <translation>
            <numerusform>%n 次无温度的验收合格会话未计入。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n accepted session(s) without a sigma left out.</source>
        <translation>
            <numerusform>%n 次无 σ 的验收合格会话未计入。</numerusform>
        </translation>
    </message>
    <message>
        <source>Archive: %1</source>
        <translation>档案：%1</translation>
    </message>
    <message>
        <source>Campaign</source>
        <translation>温度试验</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>开始时间 (UTC)</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>工位</translation>
    </message>
    <message>
        <source>Mean (°C)</source>
        <translation>平均温度 (°C)</translation>
    </message>
    <message>
        <source>Span (°C)</source>
        <translation>温度范围 (°C)</translation>
    </message>
    <message>
        <source>Rate (°C/h)</source>
        <translation>温变率 (°C/h)</translation>
    </message>
    <message>
        <source>A session heats or cools by its own rate where it exceeds %1 °C/h, else by its temperature against the previous session&apos;s.</source>
        <translation>温变率超过 %1 °C/h 的会话按其自身温变率判定升温或降温，否则按其温度与上一次会话温度的比较判定。</translation>
    </message>
    <message>
        <source>Outliers</source>
        <translation>异常值</translation>
    </message>
    <message>
        <source>None: every session lies within %1 of its own sigma of the model.</source>
        <translation>无：每次会话与模型之差均在其自身 σ 的 %1 倍以内。</translation>
    </message>
    <message>
        <source>Residual / 1σ</source>
        <translation>残差 / 1σ</translation>
    </message>
    <message>
        <source>Hysteresis</source>
        <translation>迟滞</translation>
    </message>
    <message>
        <source>No heating and cooling session within %1 °C of each other.</source>
        <translation>没有温度相差 %1 °C 以内的升温与降温会话。</translation>
    </message>
    <message>
        <source>Heating</source>
        <translation>升温</translation>
    </message>
    <message>
        <source>Cooling</source>
        <translation>降温</translation>
    </message>
    <message>
        <source>Largest |z|</source>
        <translation>|z| 最大的参数</translation>
    </message>
    <message>
        <source>Heating − cooling</source>
        <translation>升温 − 降温</translation>
    </message>
    <message>
        <source>Pairs of a heating and a cooling session within %1 °C: their difference with the model&apos;s change between the two temperatures taken out, and its z against both sessions&apos; sigmas. Every parameter&apos;s is in the rinscal-thermal/1 file.</source>
        <translation>温度相差 %1 °C 以内的升温与降温会话对：二者之差（已扣除模型在两个温度之间的变化）及其相对两次会话 σ 的 z 值。每个参数的结果见 rinscal-thermal/1 文件。</translation>
    </message>
    <message>
        <source>Coefficients</source>
        <translation>温度系数</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>阶次</translation>
    </message>
    <message>
        <source>c1 (/°C)</source>
        <translation>c1 (/°C)</translation>
    </message>
    <message>
        <source>c2 (/°C²)</source>
        <translation>c2 (/°C²)</translation>
    </message>
    <message>
        <source>Each parameter fitted by weighted least squares over the sessions&apos; mean temperatures, weighted by each session&apos;s sigma; c1 in the unit per °C, c2 per °C². Order 2 is kept only where |c2 / σ| of the quadratic fit exceeds %1 (c2 / σ is that test; — where it was not tried). Where χ² / dof exceeds 1 the sessions scatter more than their sigmas claim and the coefficients&apos; sigmas are scaled by its square root. Order 0: not in the model, a session has no sigma for it. The model holds from %2 to %3 °C; beyond, it extrapolates.</source>
        <translation>各参数以会话平均温度为自变量、按各次会话的 σ 加权最小二乘拟合；c1 的单位为参数单位 /°C，c2 为 /°C²。仅当二次拟合的 |c2 / σ| 超过 %1 时保留二阶（c2 / σ 即该检验；— 表示未做该检验）。χ² / dof 大于 1 时，会话的离散大于其 σ 所示，系数的 σ 按其平方根放大。阶次 0：该参数不在模型中，有会话没有它的 σ。模型适用于 %2 至 %3 °C，超出此范围为外推。</translation>
    </message>
    <message>
        <source>Temperature (°C)</source>
        <translation>温度 (°C)</translation>
    </message>
    <message>
        <source>model ± 1σ</source>
        <translation>模型 ± 1σ</translation>
    </message>
    <message>
        <source>model, order %1</source>
        <translation>模型，%1 阶</translation>
    </message>
    <message>
        <source>direction unknown</source>
        <translation>方向未知</translation>
    </message>
    <message>
        <source>not in the log</source>
        <translation>日志中没有</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>mean %1 °C, span %2 °C, rate %3 °C/h</source>
        <translation>均值 %1 °C，温度范围 %2 °C，温变率 %3 °C/h</translation>
    </message>
    <message>
        <source>With the calibration&apos;s uncertainty, RMS (nmi/h)</source>
        <translation>计入标定不确定度的期望值，RMS (nmi/h)</translation>
    </message>
    <message>
        <source>Largest RMS radial error with it (m)</source>
        <translation>计入标定不确定度的最大 RMS 径向误差 (m)</translation>
    </message>
    <message>
        <source>Growth: least-squares slope through the origin of the radial error of the rotation centre against time. Noise-limited: the same slope of the RMS radial error that the fine alignment and the sensor white noise predict (propagated covariance); with the calibration&apos;s uncertainty: with the parameters&apos; sigma propagated too. Heading against %1.</source>
        <translation>增长率：转动中心径向误差随时间变化的过原点最小二乘斜率。噪声极限：由精对准和传感器白噪声预测的 RMS 径向误差的同一斜率（传播协方差）；计入标定不确定度：同时传播参数的 σ。航向误差相对于%1。</translation>
    </message>
    <message>
        <source>Consistency</source>
        <translation>与标定的一致性</translation>
    </message>
    <message>
        <source>%1σ with the calibration</source>
        <translation>计入标定的 %1σ</translation>
    </message>
    <message>
        <source>consistency with the calibration not judged: the parameters have no sigma</source>
        <translation>未判断与标定的一致性：参数没有 σ</translation>
    </message>
    <message>
        <source>not consistent with the calibration: radial error %2σ of its prediction at %3 h, beyond %1σ</source>
        <translation>与标定不一致：径向误差于 %3 h 达到其预测值的 %2σ，超出 %1σ</translation>
    </message>
    <message>
        <source>; free navigation </source>
        <translation>；纯惯性导航 </translation>
    </message>
    <message>
        <source>consistent with the calibration: radial error within %1σ of its prediction (at most %2σ)</source>
        <translation>与标定一致：径向误差在其预测值的 %1σ 以内（最大 %2σ）</translation>
    </message>
    <message>
        <source>, guard band %1σ on the change</source>
        <translation>，变化量保护带 %1σ</translation>
    </message>
    <message>
        <source>Guard band %1σ: a change limit is met only where |Δ| + %1 × 1-sigma is within it; FAIL Δ+%1σ: the change alone is within its limit, not with the guard band.</source>
        <translation>保护带 %1σ：仅当 |Δ| + %1 × 1σ 在限值内时才满足变化量限值；不合格 Δ+%1σ：变化量本身在限值内，加上保护带后超出。</translation>
    </message>
    <message>
        <source>%1 of %2 parameters outside the limits, %3 only by the guard band (rows FAIL Δ+%4σ).</source>
        <translation>%2 个参数中有 %1 个超出限值，其中 %3 个仅因保护带超出（“不合格 Δ+%4σ”行）。</translation>
    </message>
    <message>
        <source>median ± %1 × robust sd</source>
        <translation>中位数 ± %1 × 稳健标准差</translation>
    </message>
    <message>
        <source>median</source>
        <translation>中位数</translation>
    </message>
    <message>
        <source>unit ± 1σ</source>
        <translation>产品 ± 1σ</translation>
    </message>
    <message>
        <source>stands out</source>
        <translation>离群</translation>
    </message>
    <message>
        <source>Each unit&apos;s value with its 1σ bar; dashed, the median; shaded, the median ± %1 × the robust sd, beyond which a unit stands out (red).</source>
        <translation>各产品的值及其 1σ 误差棒；虚线为中位数；阴影为中位数 ± %1 × 稳健标准差，超出者为离群产品（红色）。</translation>
    </message>
    <message>
        <source>Stand certificate %1 not valid on %2 (due %3): rejected.</source>
        <translation>转台校准证书 %1 在 %2 无效（有效期至 %3）：验收不合格。</translation>
    </message>
    <message>
        <source>Stand certificate %1 not valid on %2 (due %3): flagged.</source>
        <translation>转台校准证书 %1 在 %2 无效（有效期至 %3）：已标记。</translation>
    </message>
    <message>
        <source>Traceability</source>
        <translation>溯源信息</translation>
    </message>
    <message>
        <source>no station record</source>
        <translation>无工位记录</translation>
    </message>
    <message>
        <source>serial %1</source>
        <translation>编号 %1</translation>
    </message>
    <message>
        <source>%1, issued %2, due %3</source>
        <translation>%1，签发 %2，有效期至 %3</translation>
    </message>
    <message>
        <source>valid on %1</source>
        <translation>%1 有效</translation>
    </message>
    <message>
        <source>OVERDUE on %1</source>
        <translation>%1 已过期</translation>
    </message>
    <message>
        <source>NOT YET ISSUED on %1</source>
        <translation>%1 尚未签发</translation>
    </message>
    <message>
        <source>: the session is rejected</source>
        <translation>：本次会话验收不合格</translation>
    </message>
    <message>
        <source>: flagged, not rejected by these limits</source>
        <translation>：已标记，此限值不据此判为不合格</translation>
    </message>
    <message>
        <source>Gimbal / turntable</source>
        <translation>框架 / 转台</translation>
    </message>
    <message>
        <source>Encoder resolution</source>
        <translation>编码器分辨率</translation>
    </message>
    <message>
        <source>Calibration certificate</source>
        <translation>校准证书</translation>
    </message>
    <message>
        <source>Certificate status</source>
        <translation>证书状态</translation>
    </message>
    <message>
        <source>Build</source>
        <translation>构建</translation>
    </message>
    <message>
        <source>Limits SHA-256</source>
        <translation>限值 SHA-256</translation>
    </message>
    <message>
        <source>Settings SHA-256</source>
        <translation>设置 SHA-256</translation>
    </message>
    <message>
        <source>The SHA-256 of the limits and the settings are of the texts the archive keeps with the session; rinscal --batch --audit --db ARCHIVE --session N checks them, and the log, again.</source>
        <translation>限值与设置的 SHA-256 取自档案随会话保存的文本；rinscal --batch --audit --db ARCHIVE --session N 会重新核对它们和日志。</translation>
    </message>
    <message>
        <source>Not accepted: the stand certificate %1 is not valid on %2 (due %3).</source>
        <translation>验收不合格：转台校准证书 %1 在 %2 无效（有效期至 %3）。</translation>
    </message>
    <message>
        <source>Flagged by the chart</source>
        <translation>控制图标记</translation>
    </message>
    <message>
        <source>Over the accepted sessions with a 1-sigma, outliers left out. Std. dev.: the sample standard deviation of the estimates; mean 1σ: the RMS of the sigmas the sessions claimed. Their ratio near 1 says the sigmas are honest and the unit stable; well above 1, the unit drifts between sessions or the filter is optimistic. An outlier lies more than %1 robust standard deviations (1.4826 x the median absolute deviation, never less than its own sigma) from the median. Outliers and flagged: session ids. Flagged: the sessions that broke a rule of the parameter&apos;s control chart, an individuals chart with its centre and 3σ limits from the first %2 accepted sessions (their mean, and for sigma the larger of their mean moving range / 1.128 and the RMS of their 1σ) and an EWMA (λ %3, L %4); the rules: 1 beyond 3σ, 2 of 3 beyond 2σ, 4 of 5 beyond 1σ (same side), 8 in a row on one side, 6 in a row trending, the EWMA beyond its limit. The plots ring the flagged points. The rules are designed for one chart: a stable unit&apos;s chart of 20 sessions is flagged somewhere in 22 % of parameters, so nearly every unit of 30 parameters shows a flag (docs/control-charts.md). A flag asks for a look at its parameter; a run of them, or rule 1 at several sessions, for action.</source>
        <translation>统计范围为带 1σ 的验收合格会话，异常值除外。标准差：各次估计值的样本标准差；平均 1σ：各会话给出的 σ 的均方根。二者之比接近 1 表明 σ 可信且产品稳定；明显大于 1 表明产品在会话之间漂移或滤波器过于乐观。异常值指偏离中位数超过 %1 个稳健标准差（1.4826 × 中位数绝对偏差，且不小于该会话自身的 σ）的估计值。异常值与控制图标记均为会话编号。控制图标记：违反该参数控制图某条规则的会话；控制图为单值图，其中心线和 3σ 控制限取自前 %2 次验收合格会话（中心线为其均值，σ 取其平均移动极差 / 1.128 与其 1σ 均方根中的较大者），另有 EWMA 图（λ %3，L %4）；规则为：1 点超出 3σ，3 点中 2 点超出 2σ，5 点中 4 点超出 1σ（同侧），连续 8 点在中心线同侧，连续 6 点单调上升或下降，EWMA 超出其控制限。图中圈出被标记的点。这些规则是针对单张控制图设计的：一个稳定产品 20 次会话的控制图约有 22 % 的参数会在某处被标记，因此含 30 个参数的产品几乎都会出现标记（docs/control-charts.md）。单个标记提示需要查看该参数；连续标记或在多次会话出现规则 1 才需要采取措施。</translation>
    </message>
    <message>
        <source>1 beyond 3σ</source>
        <translation>1 点超出 3σ</translation>
    </message>
    <message>
        <source>2 of 3 beyond 2σ (same side)</source>
        <translation>3 点中 2 点超出 2σ（同侧）</translation>
    </message>
    <message>
        <source>4 of 5 beyond 1σ (same side)</source>
        <translation>5 点中 4 点超出 1σ（同侧）</translation>
    </message>
    <message>
        <source>8 in a row on one side</source>
        <translation>连续 8 点在中心线同侧</translation>
    </message>
    <message>
        <source>6 in a row trending</source>
        <translation>连续 6 点单调上升或下降</translation>
    </message>
    <message>
        <source>EWMA beyond its limit</source>
        <translation>EWMA 超出其控制限</translation>
    </message>
    <message>
        <source>centre</source>
        <translation>中心线</translation>
    </message>
    <message>
        <source>UCL, LCL</source>
        <translation>上、下控制限</translation>
    </message>
    <message>
        <source>LCL</source>
        <translation>下控制限</translation>
    </message>
    <message>
        <source>end of baseline</source>
        <translation>基线结束</translation>
    </message>
    <message>
        <source>Session %1: %2</source>
        <translation>会话 %1：%2</translation>
    </message>
    <message>
        <source>flagged</source>
        <translation>被标记</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::AllanView</name>
    <message>
        <source>%1: computing the Allan deviation of the static dwells...</source>
        <translation>%1：正在计算静止时段的 Allan 标准差……</translation>
    </message>
    <message>
        <source>Open a log (File › Open log) to see the Allan deviation of its static dwells.</source>
        <translation>打开日志（文件 › 打开日志）以查看其静止时段的 Allan 标准差。</translation>
    </message>
    <message>
        <source>%1: %2. The calibration takes its noise from the Calibration panel, else the defaults.</source>
        <translation>%1：%2。标定采用“标定”面板中的噪声，否则采用默认值。</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n static dwell(s), %2 s in all; overlapping Allan deviation (IEEE Std 952 / 1293), bars and ± are 1-sigma, dashed the fitted terms, “&lt;” a term the curve does not show. White noise for the filter (the noisiest axis): ARW %3 deg/√h%4, VRW %5 ug/√Hz%6.</source>
        <translation>
            <numerusform>%1：%n 段静止时段，共 %2 s；重叠 Allan 标准差（IEEE Std 952 / 1293），误差棒和 ± 为 1σ，虚线为拟合项，“&lt;”表示曲线未显示的项。滤波器所用白噪声（噪声最大的轴）：ARW %3 deg/√h%4，VRW %5 ug/√Hz%6。</numerusform>
        </translation>
    </message>
    <message>
        <source> (not usable)</source>
        <translation>（不可用）</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ArchiveBrowser</name>
    <message>
        <source>Filter: operator, state, source, date...</source>
        <translation>筛选：操作员、状态、来源、日期……</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>产品</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>Show the results and the stored convergence plots (no recomputation)</source>
        <translation>显示结果和已存储的收敛曲线（不重新计算）</translation>
    </message>
    <message>
        <source>Compare two</source>
        <translation>比较两次</translation>
    </message>
    <message>
        <source>Select two sessions: their parameter sets side by side</source>
        <translation>选择两次会话：并列显示其参数组</translation>
    </message>
    <message>
        <source>Delete...</source>
        <translation>删除……</translation>
    </message>
    <message>
        <source>Select two sessions and press Compare to see their parameter sets side by side.</source>
        <translation>选择两次会话并点击“比较两次”，并列查看其参数组。</translation>
    </message>
    <message>
        <source>All units</source>
        <translation>全部产品</translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>无法打开该会话</translation>
    </message>
    <message>
        <source>Cannot compare</source>
        <translation>无法比较</translation>
    </message>
    <message>
        <source>Session %1 has no parameter set.</source>
        <translation>第 %1 次会话没有参数组。</translation>
    </message>
    <message>
        <source>Session %1</source>
        <translation>第 %1 次会话</translation>
    </message>
    <message>
        <source>Session %2 minus session %1: every difference within the change limits.</source>
        <translation>第 %2 次会话减第 %1 次会话：所有差值均在变化限值内。</translation>
    </message>
    <message>
        <source>Session %2 minus session %1: %3 parameter(s) differ by more than the change limit (highlighted).</source>
        <translation>第 %2 次会话减第 %1 次会话：%3 个参数的差值超出变化限值（已高亮）。</translation>
    </message>
    <message>
        <source>Delete session</source>
        <translation>删除会话</translation>
    </message>
    <message>
        <source>Delete session %1 with its parameter sets, acceptance results and history?
This cannot be undone; the deletion is recorded in the audit trail.</source>
        <translation>删除第 %1 次会话及其参数组、验收结果和历史记录？
此操作无法撤销；删除操作将记入审计记录。</translation>
    </message>
    <message>
        <source>Cannot delete the session</source>
        <translation>无法删除该会话</translation>
    </message>
    <message>
        <source>Compare sessions</source>
        <translation>比较会话</translation>
    </message>
    <message>
        <source>Select exactly two sessions to compare.</source>
        <translation>请恰好选择两次会话进行比较。</translation>
    </message>
    <message>
        <source>Unit history</source>
        <translation>标定历史</translation>
    </message>
    <message>
        <source>Every parameter of the selected session&apos;s unit over its sessions</source>
        <translation>所选会话对应产品的各参数在历次会话中的变化</translation>
    </message>
    <message>
        <source>archive file, or postgresql://USER@HOST:PORT/DBNAME</source>
        <translation>档案文件，或 postgresql://用户@主机:端口/数据库名</translation>
    </message>
    <message>
        <source>A station&apos;s SQLite file, or the lab&apos;s shared archive postgresql://USER@HOST:PORT/DBNAME[?host=/socket/dir&amp;sslmode=MODE]. The password comes from PGPASSWORD or ~/.pgpass, never from here.</source>
        <translation>工位的 SQLite 档案文件，或实验室的共享档案 postgresql://USER@HOST:PORT/DBNAME[?host=/socket/dir&amp;sslmode=MODE]。密码取自 PGPASSWORD 或 ~/.pgpass，不在此处填写。</translation>
    </message>
    <message>
        <source>Open archive</source>
        <translation>打开档案</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>档案</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>比较</translation>
    </message>
    <message>
        <source>Fleet</source>
        <comment>the archive&apos;s units as a production lot</comment>
        <translation>批次</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::AxisDelegate</name>
    <message>
        <source>inner</source>
        <translation>内框</translation>
    </message>
    <message>
        <source>outer</source>
        <translation>外框</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::CalibrationController</name>
    <message>
        <source>Simulating the session</source>
        <translation>正在仿真会话</translation>
    </message>
    <message numerus="yes">
        <source>Preparing %n sample(s)</source>
        <translation>
            <numerusform>正在准备 %n 个采样</numerusform>
        </translation>
    </message>
    <message>
        <source>A calibration is already running.</source>
        <translation>已有标定正在运行。</translation>
    </message>
    <message>
        <source>There is no data to calibrate: open a log or choose a simulated session.</source>
        <translation>没有可标定的数据：请打开日志或选择仿真会话。</translation>
    </message>
    <message>
        <source>cancelled by the operator</source>
        <translation>已被操作员取消</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::CalibrationPanel</name>
    <message>
        <source>Coarse alignment</source>
        <translation>粗对准</translation>
    </message>
    <message>
        <source>Reverse pass, round %1 of %2</source>
        <translation>逆向滤波，第 %1 轮，共 %2 轮</translation>
    </message>
    <message>
        <source>Forward pass, round %1 of %2</source>
        <translation>正向滤波，第 %1 轮，共 %2 轮</translation>
    </message>
    <message>
        <source>%1 · %2 % · ETA %3</source>
        <translation>%1 · %2 % · 预计剩余 %3</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>数据来源</translation>
    </message>
    <message>
        <source>Open log</source>
        <translation>打开日志</translation>
    </message>
    <message>
        <source>Simulated session</source>
        <translation>仿真会话</translation>
    </message>
    <message>
        <source>Connected device</source>
        <translation>已连接设备</translation>
    </message>
    <message>
        <source>no log open (File › Open log)</source>
        <translation>未打开日志（文件 › 打开日志）</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Navigation grade: ring-laser gyros 0.0005 deg/√h, quartz accelerometers 20 ug/√Hz (the paper&apos;s Section 5); degraded: five times that noise</source>
        <translation>导航级：激光陀螺 0.0005 deg/√h，石英加速度计 20 ug/√Hz（论文第 5 节）；降级：噪声为其五倍</translation>
    </message>
    <message>
        <source>Base seed of the noise sources (as rinscal --batch --seed)</source>
        <translation>噪声源的基础随机种子（同 rinscal --batch --seed）</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>纬度</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>经度</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <source>Base heading</source>
        <translation>基座航向</translation>
    </message>
    <message>
        <source>Sensor grade</source>
        <translation>传感器等级</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>IMU rate</source>
        <translation>IMU 采样率</translation>
    </message>
    <message>
        <source>Rotation path and session length: the path editor&apos;s.</source>
        <translation>转位方案和会话时长：取自转位方案编辑器。</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>Backtracking</source>
        <translation>回溯</translation>
    </message>
    <message>
        <source>Traditional</source>
        <translation>传统</translation>
    </message>
    <message>
        <source>Backtracking: a reverse pass over the stored data, then a forward pass (paper Section 4). Traditional: one forward pass.</source>
        <translation>回溯：先对存储的数据进行逆向滤波，再进行正向滤波（论文第 4 节）。传统：一次正向滤波。</translation>
    </message>
    <message>
        <source>Scheme</source>
        <translation>标定方案</translation>
    </message>
    <message>
        <source>Rounds</source>
        <translation>轮数</translation>
    </message>
    <message>
        <source>Measurement rate</source>
        <translation>量测频率</translation>
    </message>
    <message>
        <source>Sensor noise (the filter&apos;s white noise)</source>
        <translation>传感器噪声（滤波器的白噪声）</translation>
    </message>
    <message>
        <source> deg/√h</source>
        <translation> deg/√h</translation>
    </message>
    <message>
        <source>Angle random walk of the gyros; an edit makes it the settings&apos; value</source>
        <translation>陀螺的角度随机游走；修改后即作为设置值</translation>
    </message>
    <message>
        <source> ug/√Hz</source>
        <translation> ug/√Hz</translation>
    </message>
    <message>
        <source>Velocity random walk of the accelerometers; an edit makes it the settings&apos; value</source>
        <translation>加速度计的速度随机游走；修改后即作为设置值</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>Back to the noise the unit declares, else what the data&apos;s static dwells show, else the defaults</source>
        <translation>恢复为产品声明的噪声，否则为数据静止时段辨识的噪声，否则为默认值</translation>
    </message>
    <message>
        <source>Gyro ARW</source>
        <translation>陀螺 ARW</translation>
    </message>
    <message>
        <source>Accel. VRW</source>
        <translation>加速度计 VRW</translation>
    </message>
    <message>
        <source>A-priori 1-sigma</source>
        <translation>先验 1σ</translation>
    </message>
    <message>
        <source>Reset to defaults</source>
        <translation>恢复默认值</translation>
    </message>
    <message>
        <source>Scheme, rounds, measurement rate and a-priori sigmas as shipped, the noise automatic</source>
        <translation>标定方案、轮数、量测频率和先验 σ 恢复出厂值，噪声设为自动</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>会话</translation>
    </message>
    <message>
        <source>optional, goes into the archive and the report</source>
        <translation>可选，写入档案和报告</translation>
    </message>
    <message>
        <source>Unit serial</source>
        <translation>产品编号</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>Acceptance limits</source>
        <translation>验收限值</translation>
    </message>
    <message>
        <source>Run calibration</source>
        <translation>运行标定</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>Ready.</source>
        <translation>就绪。</translation>
    </message>
    <message>
        <source>As set here, whatever the data show; the result checks them against the data.</source>
        <translation>按此处设置，不论数据如何；结果会将其与数据进行核对。</translation>
    </message>
    <message>
        <source>The simulated unit declares its sensors&apos; noise.</source>
        <translation>仿真产品声明其传感器噪声。</translation>
    </message>
    <message>
        <source>Identifying the log&apos;s noise from its static dwells...</source>
        <translation>正在由静止时段辨识日志的噪声……</translation>
    </message>
    <message numerus="yes">
        <source>From the log&apos;s %n static dwell(s) (Allan deviation, the noisiest axis of each triad).</source>
        <translation>
            <numerusform>来自日志的 %n 段静止时段（Allan 标准差，取每组三轴中噪声最大的轴）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Starting...</source>
        <translation>正在启动……</translation>
    </message>
    <message>
        <source>Data time %1 s · elapsed %2</source>
        <translation>数据时间 %1 s · 已用时 %2</translation>
    </message>
    <message>
        <source>Navigation grade (paper)</source>
        <translation>导航级（论文）</translation>
    </message>
    <message>
        <source>Degraded (5 × noise)</source>
        <translation>降级（5 倍噪声）</translation>
    </message>
    <message>
        <source>Noise-free</source>
        <translation>无噪声</translation>
    </message>
    <message>
        <source>connect to a unit in the Device dock first (Device › Connect to RINS...)</source>
        <translation>请先在设备面板中连接产品（设备 › 连接旋转惯导...）</translation>
    </message>
    <message>
        <source>A session on this unit as the Device dock sets it up: its t_c, acceptance limits and recording; online backtracking with the shipped filter settings and the noise the unit declares, else what its static dwells show. The result comes to Results and the archive.</source>
        <translation>按设备面板的设置在该产品上进行会话：其 t_c、验收限值和记录；以出厂滤波器设置和产品声明的噪声（否则为其静止时段辨识的噪声）进行在线回溯标定。结果显示在“结果”中并存入档案。</translation>
    </message>
    <message>
        <source>Estimated (the 40th state)</source>
        <translation>估计（第 40 维状态）</translation>
    </message>
    <message>
        <source>Off (the paper&apos;s 39 states)</source>
        <translation>关闭（论文的 39 维状态）</translation>
    </message>
    <message>
        <source>The accelerometers sampled late against the gyros: estimated as the filter&apos;s 40th state, or left out, where the model check rejects a run whose data show a delay.</source>
        <translation>加速度计相对陀螺的采样延迟：作为滤波器的第 40 维状态估计；若关闭，数据显示存在延迟时模型检验判定该次标定不合格。</translation>
    </message>
    <message>
        <source>From the data (model check)</source>
        <translation>由数据决定（模型检验）</translation>
    </message>
    <message>
        <source>Random walk of the strengths below</source>
        <translation>按下列强度的随机游走</translation>
    </message>
    <message>
        <source>Off (constant biases)</source>
        <translation>关闭（零偏为常值）</translation>
    </message>
    <message>
        <source>From the data: constant biases unless the model check finds them drifting, then random walks of the default strengths. The biases reported are those at the end of the session.</source>
        <translation>由数据决定：零偏取常值，除非模型检验发现零偏漂移，此时按默认强度的随机游走估计。报告的零偏为标定结束时的值。</translation>
    </message>
    <message>
        <source> deg/h/√h</source>
        <translation> deg/h/√h</translation>
    </message>
    <message>
        <source> ug/√h</source>
        <translation> ug/√h</translation>
    </message>
    <message>
        <source>Accelerometer delay</source>
        <translation>加速度计时间延迟</translation>
    </message>
    <message>
        <source>Bias drift</source>
        <translation>零偏漂移</translation>
    </message>
    <message>
        <source>Gyro bias drift</source>
        <translation>陀螺零偏漂移</translation>
    </message>
    <message>
        <source>Accel. bias drift</source>
        <translation>加速度计零偏漂移</translation>
    </message>
    <message>
        <source>The biases&apos; temperature coefficients, b(T) = b + k (T - T_mean), as six more states: for a session whose temperature changes by 2 degC or more (a warm-up). On a steadier session they are left out with a warning.</source>
        <translation>零偏的温度系数，b(T) = b + k (T - T_mean)，作为另外六个状态：用于温度变化 2 °C 或以上的会话（预热）。温度更稳定的会话不估计它们，并给出警告。</translation>
    </message>
    <message>
        <source>Bias vs temperature</source>
        <translation>零偏温度系数</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Estimated (6 states)</source>
        <translation>估计（6 个状态）</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::CalibrationWorkbench</name>
    <message>
        <source>Archive not available: %1</source>
        <translation>档案不可用：%1</translation>
    </message>
    <message>
        <source>a calibration is running</source>
        <translation>标定正在运行</translation>
    </message>
    <message>
        <source>a verification is running</source>
        <translation>验证正在运行</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>Convergence</source>
        <translation>收敛过程</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>档案</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>验证</translation>
    </message>
    <message>
        <source>Run the calibration with the settings of the Calibration panel (Ctrl+R)</source>
        <translation>按“标定”面板的设置运行标定 (Ctrl+R)</translation>
    </message>
    <message>
        <source>&amp;Cancel calibration</source>
        <translation>取消标定(&amp;C)</translation>
    </message>
    <message>
        <source>The acceptance report of the results shown</source>
        <translation>当前显示结果的验收报告</translation>
    </message>
    <message>
        <source>Session %1 is now the unit&apos;s active parameter set</source>
        <translation>第 %1 次会话现为该产品的有效参数组</translation>
    </message>
    <message>
        <source>%1 (%2 Hz, %3 s)</source>
        <translation>%1（%2 Hz，%3 s）</translation>
    </message>
    <message>
        <source>Cannot simulate this path</source>
        <translation>无法仿真此转位方案</translation>
    </message>
    <message>
        <source>Cannot start the calibration</source>
        <translation>无法开始标定</translation>
    </message>
    <message>
        <source>Complete · accepted</source>
        <translation>完成 · 验收合格</translation>
    </message>
    <message>
        <source>Complete · rejected</source>
        <translation>完成 · 验收不合格</translation>
    </message>
    <message>
        <source>Cancelled · archived as aborted</source>
        <translation>已取消 · 按中止归档</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <source> · session %1</source>
        <translation> · 第 %1 次会话</translation>
    </message>
    <message>
        <source>Archive: %1</source>
        <translation>档案：%1</translation>
    </message>
    <message>
        <source>Aborted: %1</source>
        <translation>已中止：%1</translation>
    </message>
    <message>
        <source>No unit is ready in the Device dock: connect to one first.</source>
        <translation>设备面板中没有就绪的产品：请先连接产品。</translation>
    </message>
    <message>
        <source>Noise</source>
        <translation>噪声</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ConvergenceView</name>
    <message>
        <source>No calibration yet: run one, or open a session from the archive.</source>
        <translation>尚无标定：请运行一次标定，或从档案中打开一次会话。</translation>
    </message>
    <message>
        <source>Error against truth</source>
        <translation>相对真值的误差</translation>
    </message>
    <message>
        <source>Simulated sessions: plot estimate minus the simulated truth</source>
        <translation>仿真会话：绘制估计值减仿真真值</translation>
    </message>
    <message>
        <source>Reset zoom</source>
        <translation>重置缩放</translation>
    </message>
    <message>
        <source>Left drag zooms, right click zooms out, middle drag pans</source>
        <translation>左键拖动放大，右键单击缩小，中键拖动平移</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>导出曲线</translation>
    </message>
    <message>
        <source>Fig. %1 · %2</source>
        <translation>图 %1 · %2</translation>
    </message>
    <message>
        <source>Waiting for the first estimates...</source>
        <translation>正在等待首批估计值……</translation>
    </message>
    <message numerus="yes">
        <source>%n point(s), %1 pass(es); latest: %2 pass at t = %3 s</source>
        <translation>
            <numerusform>%n 个点，%1 遍滤波；最新：%2滤波，t = %3 s</numerusform>
        </translation>
    </message>
    <message>
        <source>reverse</source>
        <translation>逆向</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>正向</translation>
    </message>
    <message>
        <source>no plot %1</source>
        <translation>无曲线 %1</translation>
    </message>
    <message>
        <source>%1: choose a .png, .svg or .pdf file</source>
        <translation>%1：请选择 .png、.svg 或 .pdf 文件</translation>
    </message>
    <message>
        <source>%1: cannot write</source>
        <translation>%1：无法写入</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG 图像 (*.png);;SVG 图形 (*.svg);;PDF 文档 (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot export the plot</source>
        <translation>无法导出曲线</translation>
    </message>
    <message>
        <source>time since the first sample (s)</source>
        <translation>自首个采样起的时间 (s)</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>IMU temperature</source>
        <translation>IMU 温度</translation>
    </message>
    <message>
        <source>Temperature: %1</source>
        <translation>温度：%1</translation>
    </message>
    <message>
        <source>(the log&apos;s samples are not open here)</source>
        <translation>（此处未打开该日志的采样）</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::DevicePanel</name>
    <message>
        <source>tcp://HOST:PORT or serial:///dev/ttyUSB0?baud=115200&amp;parity=none</source>
        <translation>tcp://主机:端口 或 serial:///dev/ttyUSB0?baud=115200&amp;parity=none</translation>
    </message>
    <message>
        <source>the archive&apos;s recordings folder</source>
        <translation>档案的记录文件夹</translation>
    </message>
    <message>
        <source>end of path</source>
        <translation>转位方案结束时</translation>
    </message>
    <message>
        <source>The reverse pass starts when the data reach t_c</source>
        <translation>数据到达 t_c 时开始逆向滤波</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>开始会话</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <source>Unit at</source>
        <translation>产品位置</translation>
    </message>
    <message>
        <source>Record to</source>
        <translation>记录到</translation>
    </message>
    <message>
        <source>t_c</source>
        <translation>t_c</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>产品</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>会话</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>%1 (%2), %3 Hz</source>
        <translation>%1（%2），%3 Hz</translation>
    </message>
    <message>
        <source>connecting to %1...</source>
        <translation>正在连接 %1……</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>已被操作员停止</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::FleetView</name>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Model</source>
        <comment>the model of RINS unit</comment>
        <translation>型号</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Unit</source>
        <comment>of measure</comment>
        <translation>单位</translation>
    </message>
    <message>
        <source>Median</source>
        <translation>中位数</translation>
    </message>
    <message>
        <source>Robust sd</source>
        <translation>稳健标准差</translation>
    </message>
    <message>
        <source>Typical 1σ</source>
        <translation>典型 1σ</translation>
    </message>
    <message>
        <source>Stand out (z)</source>
        <translation>离群产品（z）</translation>
    </message>
    <message>
        <source>Each unit by its latest accepted session. A unit stands out where it lies more than %1 robust standard deviations from the median (the modified z-score of Iglewicz and Hoaglin); the robust sd is 1.4826 × the median absolute deviation, never less than the typical unit 1σ.</source>
        <translation>每台产品取其最近一次验收合格的会话。偏离中位数超过 %1 个稳健标准差的产品即为离群（Iglewicz 与 Hoaglin 的修正 z 分数）；稳健标准差为 1.4826 × 中位数绝对偏差，且不小于产品的典型 1σ。</translation>
    </message>
    <message>
        <source>All models</source>
        <translation>全部型号</translation>
    </message>
    <message>
        <source>(none)</source>
        <comment>a unit without a model</comment>
        <translation>（无）</translation>
    </message>
    <message>
        <source>No archive open.</source>
        <translation>未打开档案。</translation>
    </message>
    <message>
        <source>The fleet cannot be read: %1</source>
        <translation>无法读取批次：%1</translation>
    </message>
    <message>
        <source>No unit has an accepted session with a sigma.</source>
        <translation>没有产品具有带 σ 的验收合格会话。</translation>
    </message>
    <message numerus="yes">
        <source>%n unit(s), each by its latest accepted session.</source>
        <translation>
            <numerusform>%n 台产品，每台取其最近一次验收合格的会话。</numerusform>
        </translation>
    </message>
    <message>
        <source>No unit stands out.</source>
        <translation>没有离群产品。</translation>
    </message>
    <message numerus="yes">
        <source>%n unit(s) stand out: %1</source>
        <translation>
            <numerusform>%n 台产品离群：%1</numerusform>
        </translation>
    </message>
    <message>
        <source>Not counted, no accepted session with a sigma: %1</source>
        <translation>未计入（无带 σ 的验收合格会话）：%1</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::GimbalPanel</name>
    <message>
        <source>Play / pause the path (F5)</source>
        <translation>播放/暂停转位方案 (F5)</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>播放速度</translation>
    </message>
    <message>
        <source>Time along the path</source>
        <translation>转位方案中的时间</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::GimbalView</name>
    <message>
        <source>&lt;b&gt;3-D view needs OpenGL&lt;/b&gt;&lt;br&gt;No OpenGL 3.2 context is available on this display (for example QT_QPA_PLATFORM=offscreen).&lt;br&gt;The path editor and playback work without it.</source>
        <translation>&lt;b&gt;三维视图需要 OpenGL&lt;/b&gt;&lt;br&gt;此显示环境没有可用的 OpenGL 3.2 上下文（例如 QT_QPA_PLATFORM=offscreen）。&lt;br&gt;转位方案编辑器和播放功能无需 OpenGL 即可使用。</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ImportDialog</name>
    <message>
        <source>Import log — %1</source>
        <translation>导入日志 — %1</translation>
    </message>
    <message>
        <source>Gimbal log</source>
        <translation>框架角日志</translation>
    </message>
    <message>
        <source>Load profile...</source>
        <translation>加载配置……</translation>
    </message>
    <message>
        <source>Save profile...</source>
        <translation>保存配置……</translation>
    </message>
    <message>
        <source>Recent profiles</source>
        <translation>最近使用的配置</translation>
    </message>
    <message>
        <source>Open log</source>
        <translation>打开日志</translation>
    </message>
    <message>
        <source>A NovAtel IMR log (binary): its header gives the rate and the scale factors, so the profile gives only the site, the serial and a gimbal log.</source>
        <translation>NovAtel IMR 日志（二进制）：其文件头给出采样率和标度因数，因此配置只需给出地点、编号和框架角日志。</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>%1  ... (the first %2 lines)</source>
        <translation>%1  ……（前 %2 行）</translation>
    </message>
    <message>
        <source>profile</source>
        <translation>配置</translation>
    </message>
    <message>
        <source>Gimbal log: no file chosen (Browse...)</source>
        <translation>框架角日志：未选择文件（浏览……）</translation>
    </message>
    <message>
        <source>
line %1: %2</source>
        <translation>
第 %1 行：%2</translation>
    </message>
    <message>
        <source>No data lines after the header lines</source>
        <translation>文件头之后没有数据行</translation>
    </message>
    <message>
        <source>Read %1 samples, %2 s from t = %3 s%4 at %5 Hz; gimbal angles: %6</source>
        <translation>已读取 %1 个采样，自 t = %3 s 起共 %2 s%4，采样率 %5 Hz；框架角：%6</translation>
    </message>
    <message>
        <source> (the whole log)</source>
        <translation>（整个日志）</translation>
    </message>
    <message>
        <source> (the start of the log)</source>
        <translation>（日志开头部分）</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>from the log&apos;s columns</source>
        <translation>来自日志的列</translation>
    </message>
    <message>
        <source>from %1</source>
        <translation>来自 %1</translation>
    </message>
    <message>
        <source>Cannot load the import profile</source>
        <translation>无法加载导入配置</translation>
    </message>
    <message>
        <source>Cannot save the import profile</source>
        <translation>无法保存导入配置</translation>
    </message>
    <message>
        <source>The profile is not complete: %1</source>
        <translation>配置不完整：%1</translation>
    </message>
    <message>
        <source>Load import profile</source>
        <translation>加载导入配置</translation>
    </message>
    <message>
        <source>Save import profile</source>
        <translation>保存导入配置</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ImportForm</name>
    <message>
        <source>Text layout</source>
        <translation>文本格式</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>Gyros</source>
        <translation>陀螺</translation>
    </message>
    <message>
        <source>Accelerometers</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <source>Gimbal angles</source>
        <translation>框架角</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>columns of the log</source>
        <translation>日志中的列</translation>
    </message>
    <message>
        <source>a separate gimbal log</source>
        <translation>单独的框架角日志</translation>
    </message>
    <message>
        <source>Angles from</source>
        <translation>角度来源</translation>
    </message>
    <message>
        <source>Gimbal log</source>
        <translation>框架角日志</translation>
    </message>
    <message>
        <source>the encoder log on the IMU log&apos;s clock</source>
        <translation>与 IMU 日志同一时钟的编码器日志</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览……</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Unit and site</source>
        <translation>产品与地点</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <source>The nominal output rate</source>
        <translation>标称输出频率</translation>
    </message>
    <message>
        <source>deg, -90 to 90</source>
        <translation>度，-90 至 90</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>度</translation>
    </message>
    <message>
        <source>m, ellipsoidal</source>
        <translation>m，椭球高</translation>
    </message>
    <message>
        <source>optional</source>
        <translation>可选</translation>
    </message>
    <message>
        <source>Output rate (Hz)</source>
        <translation>输出频率 (Hz)</translation>
    </message>
    <message>
        <source>Latitude (deg)</source>
        <translation>纬度 (deg)</translation>
    </message>
    <message>
        <source>Longitude (deg)</source>
        <translation>经度 (deg)</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>高度 (m)</translation>
    </message>
    <message>
        <source>Unit serial</source>
        <translation>产品编号</translation>
    </message>
    <message>
        <source>An IMR log&apos;s header gives its rate</source>
        <translation>IMR 日志的文件头给出其采样率</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ImportPreviewPlot</name>
    <message>
        <source>Gyros</source>
        <translation>陀螺</translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation>deg/s</translation>
    </message>
    <message>
        <source>Accelerometers</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <source>m/s^2</source>
        <translation>m/s^2</translation>
    </message>
    <message>
        <source>Gimbal angles</source>
        <translation>框架角</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>度</translation>
    </message>
    <message>
        <source>outer</source>
        <translation>外框</translation>
    </message>
    <message>
        <source>inner</source>
        <translation>内框</translation>
    </message>
    <message>
        <source>Gimbal angles: none in this import</source>
        <translation>框架角：此次导入中没有</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>IMU</source>
        <translation>IMU</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::LimitsChooser</name>
    <message>
        <source>What the run&apos;s verdict checks: the shipped defaults or a rinscal-limits/1 file</source>
        <translation>本次运行的结论依据：出厂默认值或 rinscal-limits/1 文件</translation>
    </message>
    <message>
        <source>Choose acceptance limits</source>
        <translation>选择验收限值</translation>
    </message>
    <message>
        <source>Acceptance limits (*.json);;All files (*)</source>
        <translation>验收限值 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Cannot use these limits</source>
        <translation>无法使用这些限值</translation>
    </message>
    <message>
        <source>Shipped defaults (%1)</source>
        <translation>出厂默认值（%1）</translation>
    </message>
    <message>
        <source>resources/limits/default.json, compiled into RINScal</source>
        <translation>resources/limits/default.json，已编译进 RINScal</translation>
    </message>
    <message>
        <source>Choose file…</source>
        <translation>选择文件……</translation>
    </message>
    <message>
        <source>Judged against: %1</source>
        <translation>判定依据：%1</translation>
    </message>
    <message>
        <source>The shipped defaults</source>
        <translation>出厂默认值</translation>
    </message>
    <message>
        <source>Judged against: %1, guard band %2σ on the change limits</source>
        <translation>判定依据：%1，变化量限值保护带 %2σ</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::MainWindow</name>
    <message>
        <source>Rotation paths (*.json);;All files (*)</source>
        <translation>转位方案 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>IMU logs (*.rlog *.csv);;All files (*)</source>
        <translation>IMU 日志 (*.rlog *.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Rotation path</source>
        <translation>转位方案</translation>
    </message>
    <message>
        <source>Observability</source>
        <translation>可观测性</translation>
    </message>
    <message>
        <source>Gimbal view</source>
        <translation>框架视图</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>新建会话(&amp;N)</translation>
    </message>
    <message>
        <source>Open &amp;log...</source>
        <translation>打开日志(&amp;L)...</translation>
    </message>
    <message>
        <source>&amp;Import log...</source>
        <translation>导入日志(&amp;I)...</translation>
    </message>
    <message>
        <source>Open a log in a unit&apos;s own layout through an import profile (Ctrl+I)</source>
        <translation>通过导入配置打开产品自有格式的日志 (Ctrl+I)</translation>
    </message>
    <message>
        <source>Open &amp;path...</source>
        <translation>打开转位方案(&amp;P)...</translation>
    </message>
    <message>
        <source>&amp;Save path</source>
        <translation>保存转位方案(&amp;S)</translation>
    </message>
    <message>
        <source>Save path &amp;as...</source>
        <translation>转位方案另存为(&amp;A)...</translation>
    </message>
    <message>
        <source>New path from &amp;Table 2</source>
        <translation>由表 2 新建转位方案(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Export report...</source>
        <translation>导出报告(&amp;E)...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Play / pause path</source>
        <translation>播放/暂停转位方案(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>重置布局(&amp;R)</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Recent files</source>
        <translation>最近的文件(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>会话(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Start calibration</source>
        <translation>开始标定(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Device</source>
        <translation>设备(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Connect to RINS...</source>
        <translation>连接旋转惯导(&amp;C)...</translation>
    </message>
    <message>
        <source>Show the device panel: connect over TCP or a serial line, start a session</source>
        <translation>显示设备面板：通过 TCP 或串口连接，开始会话</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <source>&amp;About RINScal</source>
        <translation>关于 RINScal(&amp;A)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop waiting for this log (Esc)</source>
        <translation>停止等待此日志 (Esc)</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <source>Reading %1...</source>
        <translation>正在读取 %1……</translation>
    </message>
    <message numerus="yes">
        <source>Read %1: %n sample(s)</source>
        <translation>
            <numerusform>已读取 %1：%n 个采样</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open log</source>
        <translation>无法打开日志</translation>
    </message>
    <message>
        <source>Reading %1 cancelled</source>
        <translation>已取消读取 %1</translation>
    </message>
    <message>
        <source>%1[*] — RINScal</source>
        <translation>%1[*] — RINScal</translation>
    </message>
    <message>
        <source>untitled path</source>
        <translation>未命名转位方案</translation>
    </message>
    <message>
        <source>Source: none (path preview)</source>
        <translation>数据来源：无（转位方案预览）</translation>
    </message>
    <message>
        <source>Unit: —</source>
        <translation>产品：—</translation>
    </message>
    <message>
        <source>Source: %1 (%2 Hz, %3 s)</source>
        <translation>数据来源：%1（%2 Hz，%3 s）</translation>
    </message>
    <message>
        <source>Unit: %1</source>
        <translation>产品：%1</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>Unsaved rotation path</source>
        <translation>转位方案未保存</translation>
    </message>
    <message>
        <source>The rotation path has unsaved changes. Discard them?</source>
        <translation>转位方案有未保存的修改。是否放弃？</translation>
    </message>
    <message>
        <source>Open IMU log</source>
        <translation>打开 IMU 日志</translation>
    </message>
    <message>
        <source>Import log</source>
        <translation>导入日志</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>所有文件 (*)</translation>
    </message>
    <message>
        <source>Open rotation path</source>
        <translation>打开转位方案</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>RINScal speaks %1 from its next start.</source>
        <translation>RINScal 将在下次启动时使用%1。</translation>
    </message>
    <message>
        <source>Opened path %1</source>
        <translation>已打开转位方案 %1</translation>
    </message>
    <message>
        <source>Cannot open rotation path</source>
        <translation>无法打开转位方案</translation>
    </message>
    <message>
        <source>Cannot save rotation path</source>
        <translation>无法保存转位方案</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <source>Save rotation path</source>
        <translation>保存转位方案</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <source>About RINScal</source>
        <translation>关于 RINScal</translation>
    </message>
    <message>
        <source>&lt;h3&gt;RINScal %1&lt;/h3&gt;&lt;p&gt;Self-calibration workstation for dual-axis rotational inertial navigation systems.&lt;/p&gt;&lt;p&gt;Revision %2&lt;/p&gt;&lt;pre&gt;%3&lt;/pre&gt;</source>
        <translation>&lt;h3&gt;RINScal %1&lt;/h3&gt;&lt;p&gt;双轴旋转惯性导航系统自标定工作站。&lt;/p&gt;&lt;p&gt;修订版本 %2&lt;/p&gt;&lt;pre&gt;%3&lt;/pre&gt;</translation>
    </message>
    <message>
        <source>&amp;Path</source>
        <translation>转位方案(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Design...</source>
        <translation>设计(&amp;D)...</translation>
    </message>
    <message>
        <source>Search for a shorter path that still meets the acceptance limits</source>
        <translation>搜索仍满足验收限值的更短转位方案</translation>
    </message>
    <message>
        <source>Design path</source>
        <translation>设计转位方案</translation>
    </message>
    <message>
        <source>S&amp;tation settings...</source>
        <translation>工位设置(&amp;T)...</translation>
    </message>
    <message>
        <source>The gimbal or turntable of this station and its calibration certificate</source>
        <translation>本工位的框架或转台及其校准证书</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::NoiseTermsModel</name>
    <message>
        <source>%1 ± %2 %3 (1-sigma)</source>
        <translation>%1 ± %2 %3（1σ）</translation>
    </message>
    <message>
        <source>Not shown by the curve: it would be seen above %1 %2</source>
        <translation>曲线未显示该项：若存在，应在 %1 %2 以上可见</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ObservabilityBars</name>
    <message>
        <source>%1: observability %2 decades (sigma ratio %3)%4

%5</source>
        <translation>%1：可观测度 %2 个数量级（σ 比 %3）%4

%5</translation>
    </message>
    <message>
        <source>, not excited</source>
        <translation>，未被激励</translation>
    </message>
    <message>
        <source>Computing observability...</source>
        <translation>正在计算可观测性……</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ObservabilityPanel</name>
    <message>
        <source>Observability per parameter: -log10(posterior/prior sigma)</source>
        <translation>各参数的可观测度：-log10(后验 σ/先验 σ)</translation>
    </message>
    <message>
        <source>Computing observability...</source>
        <translation>正在计算可观测性……</translation>
    </message>
    <message>
        <source>Uncertainty reduction per parameter, -log10(posterior/prior sigma); hover for details</source>
        <translation>各参数的不确定度下降量，-log10(后验 σ/先验 σ)；悬停查看详情</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ObservabilityRunner</name>
    <message numerus="yes">
        <source>The path has %n problem(s); fix them to see its observability.</source>
        <translation>
            <numerusform>该转位方案有 %n 个问题；修正后才能查看其可观测性。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ParameterComparisonModel</name>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>差值</translation>
    </message>
    <message>
        <source>Change limit</source>
        <translation>变化限值</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::PathDesignDialog</name>
    <message>
        <source>Design a rotation path</source>
        <translation>设计转位方案</translation>
    </message>
    <message>
        <source>Session length:</source>
        <translation>会话时长：</translation>
    </message>
    <message>
        <source>As short as possible (up to 30 minutes)</source>
        <translation>尽可能短（最长 30 分钟）</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source> deg/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>The same seed and constraints give the same path</source>
        <translation>相同的种子和约束得到相同的转位方案</translation>
    </message>
    <message>
        <source>Quick</source>
        <translation>快速</translation>
    </message>
    <message>
        <source>Normal</source>
        <translation>常规</translation>
    </message>
    <message>
        <source>Thorough</source>
        <translation>充分</translation>
    </message>
    <message>
        <source>Constraints</source>
        <translation>约束</translation>
    </message>
    <message>
        <source>Minimum dwell:</source>
        <translation>最短停留：</translation>
    </message>
    <message>
        <source>Rotation rate:</source>
        <translation>转动角速率：</translation>
    </message>
    <message>
        <source>Acceptance limits (1-sigma):</source>
        <translation>验收限值（1σ）：</translation>
    </message>
    <message>
        <source>Search effort:</source>
        <translation>搜索强度：</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>种子：</translation>
    </message>
    <message>
        <source>Rotations of ±90 and ±180 degrees about either axis; the calibration predicted is the default backtracking one with the default sensor noise.</source>
        <translation>绕任一轴转动 ±90° 和 ±180°；预测的标定为默认传感器噪声下的默认回溯标定。</translation>
    </message>
    <message>
        <source>Press Design to search.</source>
        <translation>按“设计”开始搜索。</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>参数组</translation>
    </message>
    <message>
        <source>Predicted 1-sigma</source>
        <translation>预测 1σ</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>设计(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>停止(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Use path</source>
        <translation>使用该方案(&amp;U)</translation>
    </message>
    <message>
        <source>Searching...</source>
        <translation>正在搜索……</translation>
    </message>
    <message>
        <source>Searching: %1 s sessions, best so far %2 % of the limits</source>
        <translation>正在搜索：%1 s 会话，目前最优为限值的 %2 %</translation>
    </message>
    <message>
        <source>Stopped; no path designed.</source>
        <translation>已停止；未设计出转位方案。</translation>
    </message>
    <message>
        <source>Cannot design: %1</source>
        <translation>无法设计：%1</translation>
    </message>
    <message>
        <source>meets every limit</source>
        <translation>满足全部限值</translation>
    </message>
    <message>
        <source>&lt;b&gt;misses a limit&lt;/b&gt; (the best found)</source>
        <translation>&lt;b&gt;未满足某项限值&lt;/b&gt;（已找到的最优方案）</translation>
    </message>
    <message numerus="yes">
        <source>Designed: %1 s, %n rotation(s), %2; the largest predicted 1-sigma is %3 % of its limit. Table 2 takes 1800 s.</source>
        <translation>
            <numerusform>已设计：%1 s，%n 次转动，%2；最大的预测 1σ 为其限值的 %3 %。表 2 需 1800 s。</numerusform>
        </translation>
    </message>
    <message>
        <source>Rotation rate, at most the gimbal&apos;s limit; the acceleration is Table 2&apos;s 20 deg/s^2. Table 2&apos;s 20 deg/s is the rate the calibration&apos;s sigma is validated at</source>
        <translation>转动角速率，不超过框架限值；角加速度取表 2 的 20 °/s²。表 2 的 20 °/s 是标定 1σ 经过验证的角速率</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::PathEditor</name>
    <message>
        <source>&amp;Add step</source>
        <translation>添加转位步(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Insert step before</source>
        <translation>在前面插入转位步(&amp;I)</translation>
    </message>
    <message>
        <source>&amp;Delete step</source>
        <translation>删除转位步(&amp;D)</translation>
    </message>
    <message>
        <source>Move step &amp;up</source>
        <translation>上移转位步(&amp;U)</translation>
    </message>
    <message>
        <source>Move step do&amp;wn</source>
        <translation>下移转位步(&amp;W)</translation>
    </message>
    <message>
        <source>Du&amp;plicate step</source>
        <translation>复制转位步(&amp;P)</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>End of the session: the last dwell lasts until then</source>
        <translation>会话结束时刻：最后一段停留持续到此时</translation>
    </message>
    <message>
        <source>Session end:</source>
        <translation>会话结束：</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#2e7d4f&apos;&gt;✔ Path valid for the gimbal limits&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#2e7d4f&apos;&gt;✔ 转位方案满足框架限制&lt;/span&gt;</translation>
    </message>
    <message numerus="yes">
        <source>&lt;span style=&apos;color:#b3261e&apos;&gt;&lt;b&gt;%n problem(s)&lt;/b&gt; — the path cannot be run as it is:&lt;/span&gt;</source>
        <translation>
            <numerusform>&lt;span style=&apos;color:#b3261e&apos;&gt;&lt;b&gt;%n 个问题&lt;/b&gt; — 该转位方案无法按现状运行：&lt;/span&gt;</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rinscal::ui::PathTableModel</name>
    <message>
        <source>Time the rotation takes with this rate and acceleration (s)</source>
        <translation>以此角速率和角加速度完成转动所需的时间 (s)</translation>
    </message>
    <message>
        <source>Rest after this rotation until the next one starts (s)</source>
        <translation>本次转动后至下一次转动开始前的停留时间 (s)</translation>
    </message>
    <message>
        <source>Where the IMU x, y, z axes point after this rotation (E N U / W S D)</source>
        <translation>本次转动后 IMU x、y、z 轴的指向（E N U / W S D，东北天/西南地）</translation>
    </message>
    <message>
        <source>Start
s</source>
        <translation>开始
s</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <source>Angle
°</source>
        <translation>角度
°</translation>
    </message>
    <message>
        <source>Rate
°/s</source>
        <translation>角速率
°/s</translation>
    </message>
    <message>
        <source>Accel
°/s²</source>
        <translation>角加速度
°/s²</translation>
    </message>
    <message>
        <source>Duration
s</source>
        <translation>转动
s</translation>
    </message>
    <message>
        <source>Dwell
s</source>
        <translation>停留
s</translation>
    </message>
    <message>
        <source>Attitude</source>
        <translation>姿态</translation>
    </message>
    <message>
        <source>Start time of the rotation (s)</source>
        <translation>转动的开始时间 (s)</translation>
    </message>
    <message>
        <source>Gimbal axis: outer (base x) or inner (IMU z)</source>
        <translation>框架轴：外框（基座 x）或内框（IMU z）</translation>
    </message>
    <message>
        <source>Rotation angle, signed (deg)</source>
        <translation>转动角度，带符号 (deg)</translation>
    </message>
    <message>
        <source>Cruise rate (deg/s)</source>
        <translation>匀速段角速率 (deg/s)</translation>
    </message>
    <message>
        <source>Angular acceleration and braking (deg/s²)</source>
        <translation>角加速度及制动 (deg/s²)</translation>
    </message>
    <message>
        <source>Duration of the rotation (s), from angle, rate and acceleration</source>
        <translation>转动时长 (s)，由角度、角速率和角加速度算得</translation>
    </message>
    <message>
        <source>Dwell after the rotation until the next one or the end (s)</source>
        <translation>转动后至下一次转动或结束的停留时间 (s)</translation>
    </message>
    <message>
        <source>IMU x, y, z axes in East-North-Up after the step (paper Table 2)</source>
        <translation>该步后 IMU x、y、z 轴在东北天坐标系中的指向（论文表 2）</translation>
    </message>
    <message>
        <source>Edit %1 of step %2</source>
        <translation>编辑第 %2 步的%1</translation>
    </message>
    <message>
        <source>Add step %1</source>
        <translation>添加第 %1 步</translation>
    </message>
    <message>
        <source>Insert step %1</source>
        <translation>插入第 %1 步</translation>
    </message>
    <message>
        <source>Delete step %1</source>
        <translation>删除第 %1 步</translation>
    </message>
    <message>
        <source>Duplicate step %1</source>
        <translation>复制第 %1 步</translation>
    </message>
    <message>
        <source>Move step %1 up</source>
        <translation>上移第 %1 步</translation>
    </message>
    <message>
        <source>Move step %1 down</source>
        <translation>下移第 %1 步</translation>
    </message>
    <message>
        <source>Set end time</source>
        <translation>设置结束时间</translation>
    </message>
    <message>
        <source>No rotations: %1 s static</source>
        <translation>无转动：静止 %1 s</translation>
    </message>
    <message>
        <source>%1 rotations · total %2 s · moving %3 s · dwell %4 s before the first, %5 s after the last, shortest %6 s</source>
        <translation>%1 次转动 · 共 %2 s · 转动 %3 s · 首次转动前停留 %4 s，末次转动后 %5 s，最短 %6 s</translation>
    </message>
    <message>
        <source>inner</source>
        <translation>内框</translation>
    </message>
    <message>
        <source>outer</source>
        <translation>外框</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ResultsTableModel</name>
    <message>
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>1-sigma of the filter after the first complete pass</source>
        <translation>第一遍完整滤波后滤波器的 1σ</translation>
    </message>
    <message>
        <source>The unit&apos;s active parameter set before this session</source>
        <translation>本次会话前该产品的有效参数组</translation>
    </message>
    <message>
        <source>Estimate minus the active set</source>
        <translation>估计值减有效参数组</translation>
    </message>
    <message>
        <source>σ: maximum 1-sigma; |Δ|: maximum change</source>
        <translation>σ：1σ 的最大值；|Δ|：变化量的最大值</translation>
    </message>
    <message>
        <source>(estimate - truth) / 1-sigma</source>
        <translation>(估计值 - 真值) / 1σ</translation>
    </message>
    <message>
        <source>RINScal calibration: unit %1, operator %2, %3, session %4, %5
</source>
        <translation>RINScal 标定：产品 %1，操作员 %2，%3，第 %4 次会话，%5
</translation>
    </message>
    <message>
        <source>not archived</source>
        <translation>未归档</translation>
    </message>
    <message>
        <source>Verdict: %1 against %2
</source>
        <translation>结论：%1（依据 %2）
</translation>
    </message>
    <message>
        <source>ACCEPTED</source>
        <translation>验收合格</translation>
    </message>
    <message>
        <source>REJECTED</source>
        <translation>验收不合格</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>记录中</translation>
    </message>
    <message>
        <source>device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>simulation</source>
        <translation>仿真</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>1-sigma</source>
        <translation>1σ</translation>
    </message>
    <message>
        <source>Active set</source>
        <translation>有效参数组</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>变化量</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>Truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <source>FAIL (guard band)</source>
        <translation>不合格（保护带）</translation>
    </message>
    <message>
        <source>Guard band %1σ on the change limits: it decided no row</source>
        <translation>变化量限值保护带 %1σ：没有由它判定的行</translation>
    </message>
    <message>
        <source>Guard band %1σ on the change limits: it decided %2</source>
        <translation>变化量限值保护带 %1σ：由它判定为不合格：%2</translation>
    </message>
    <message>
        <source>Stand certificate %1 valid on %2 (due %3)</source>
        <translation>转台校准证书 %1 在 %2 有效（有效期至 %3）</translation>
    </message>
    <message>
        <source>Stand certificate %1 OVERDUE on %2 (due %3)</source>
        <translation>转台校准证书 %1 在 %2 已过期（有效期至 %3）</translation>
    </message>
    <message>
        <source>Stand certificate %1 not yet issued on %2</source>
        <translation>转台校准证书 %1 在 %2 尚未签发</translation>
    </message>
    <message>
        <source>: rejected</source>
        <translation>：验收不合格</translation>
    </message>
    <message>
        <source>: flagged, not rejected by these limits</source>
        <translation>：已标记，此限值不据此判为不合格</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::ResultsView</name>
    <message>
        <source>Copy</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>The table to the clipboard</source>
        <translation>将表格复制到剪贴板</translation>
    </message>
    <message>
        <source>As aligned &amp;text</source>
        <translation>对齐文本(&amp;T)</translation>
    </message>
    <message>
        <source>As &amp;CSV</source>
        <translation>CSV(&amp;C)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Files for the archive, the navigation computer and QA</source>
        <translation>用于档案、导航计算机和质量保证的文件</translation>
    </message>
    <message>
        <source>Parameter set (&amp;JSON)...</source>
        <translation>参数组 (&amp;JSON)...</translation>
    </message>
    <message>
        <source>The parameter set with 1-sigma (rinscal-params/1)</source>
        <translation>含 1σ 的参数组 (rinscal-params/1)</translation>
    </message>
    <message>
        <source>&amp;Compensation file...</source>
        <translation>补偿文件(&amp;C)...</translation>
    </message>
    <message>
        <source>The compensation for the navigation computer (rinscal-compensation 1)</source>
        <translation>导航计算机的补偿文件 (rinscal-compensation 1)</translation>
    </message>
    <message>
        <source>PDF &amp;report...</source>
        <translation>PDF 报告(&amp;R)...</translation>
    </message>
    <message>
        <source>The acceptance report, as rinscal --batch --report</source>
        <translation>验收报告，同 rinscal --batch --report</translation>
    </message>
    <message>
        <source>Make active for this unit</source>
        <translation>设为该产品的有效参数</translation>
    </message>
    <message>
        <source>Write this set as the unit&apos;s active parameter set (asks first; audited)</source>
        <translation>将此参数组写为该产品的有效参数组（先确认；记入审计）</translation>
    </message>
    <message>
        <source>No results yet</source>
        <translation>尚无结果</translation>
    </message>
    <message>
        <source>ABORTED — estimates so far, not judged</source>
        <translation>已中止 — 当前估计值，未判定</translation>
    </message>
    <message>
        <source>FAILED — %1</source>
        <translation>失败 — %1</translation>
    </message>
    <message>
        <source>ACCEPTED against %1 — all %2 parameters within the limits</source>
        <translation>验收合格（依据 %1）— 全部 %2 个参数均在限值内</translation>
    </message>
    <message>
        <source>REJECTED against %1 — the sigma is not consistent with the data</source>
        <translation>验收不合格（依据 %1）— σ 与数据不一致</translation>
    </message>
    <message>
        <source>REJECTED against %1 — %2 of %3 parameters outside the limits, and the sigma is not consistent with the data</source>
        <translation>验收不合格（依据 %1）— %3 个参数中有 %2 个超出限值，且 σ 与数据不一致</translation>
    </message>
    <message>
        <source>REJECTED against %1 — %2 of %3 parameters outside the limits</source>
        <translation>验收不合格（依据 %1）— %3 个参数中有 %2 个超出限值</translation>
    </message>
    <message>
        <source>Unit %1</source>
        <translation>产品 %1</translation>
    </message>
    <message>
        <source>operator %1</source>
        <translation>操作员 %1</translation>
    </message>
    <message>
        <source>%1 s of data</source>
        <translation>数据 %1 s</translation>
    </message>
    <message>
        <source>archive session %1</source>
        <translation>档案第 %1 次会话</translation>
    </message>
    <message>
        <source>not archived</source>
        <translation>未归档</translation>
    </message>
    <message>
        <source>compared with the active set of session %1</source>
        <translation>与第 %1 次会话的有效参数组比较</translation>
    </message>
    <message>
        <source>no active set to compare with</source>
        <translation>无可比较的有效参数组</translation>
    </message>
    <message>
        <source>Noise: ARW %1 deg/√h (%2), VRW %3 ug/√Hz (%4).</source>
        <translation>噪声：ARW %1 deg/√h（%2），VRW %3 ug/√Hz（%4）。</translation>
    </message>
    <message>
        <source> Consistency: not judged.</source>
        <translation> 一致性：未判定。</translation>
    </message>
    <message>
        <source> Consistency: the sigma agrees with the data.</source>
        <translation> 一致性：σ 与数据相符。</translation>
    </message>
    <message>
        <source> Consistency: FAILED, not accepted on its sigma:</source>
        <translation> 一致性：不合格，σ 不予认可：</translation>
    </message>
    <message>
        <source>Noise: not recorded with this session.</source>
        <translation>噪声：本次会话未记录。</translation>
    </message>
    <message>
        <source>Export parameter set</source>
        <translation>导出参数组</translation>
    </message>
    <message>
        <source>Parameter sets (*.json)</source>
        <translation>参数组 (*.json)</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>无法导出</translation>
    </message>
    <message>
        <source>Export compensation file</source>
        <translation>导出补偿文件</translation>
    </message>
    <message>
        <source>Compensation files (*.comp *.txt)</source>
        <translation>补偿文件 (*.comp *.txt)</translation>
    </message>
    <message>
        <source>Export acceptance report</source>
        <translation>导出验收报告</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF 文档 (*.pdf)</translation>
    </message>
    <message>
        <source>Cannot write the report</source>
        <translation>无法写入报告</translation>
    </message>
    <message>
        <source>Make the parameter set of session %1 the active set of unit %2?

The navigation computer&apos;s compensation should then be updated; the change is recorded in the audit trail.</source>
        <translation>将第 %1 次会话的参数组设为产品 %2 的有效参数组？

随后应更新导航计算机中的补偿参数；此更改将记入审计记录。</translation>
    </message>
    <message>
        <source>Cannot activate</source>
        <translation>无法设为有效</translation>
    </message>
    <message>
        <source>Session %1 has no estimate.</source>
        <translation>第 %1 次会话没有估计值。</translation>
    </message>
    <message>
        <source>REJECTED against %1 — the data show an effect the error model leaves out</source>
        <translation>按 %1 验收不合格 — 数据显示误差模型未包含的效应</translation>
    </message>
    <message>
        <source>REJECTED against %1 — %2 of %3 parameters outside the limits, and the data show an effect the error model leaves out</source>
        <translation>按 %1 验收不合格 — %3 个参数中有 %2 个超出限值，且数据显示误差模型未包含的效应</translation>
    </message>
    <message>
        <source>Model check: %1</source>
        <translation>模型检验：%1</translation>
    </message>
    <message>
        <source>Temperature: %1.</source>
        <translation>温度：%1。</translation>
    </message>
    <message>
        <source>REJECTED against %1 — the stand&apos;s calibration certificate is not valid on the session&apos;s date</source>
        <translation>验收不合格（依据 %1）— 转台校准证书在会话日期无效</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::SessionListModel</name>
    <message>
        <source>%1 nmi/h, %2</source>
        <translation>%1 nmi/h，%2</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>fail</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>%1 UTC: %2 on %3</source>
        <translation>%1 UTC：%3 上的%2</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>已中断</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>验收合格</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>验收不合格</translation>
    </message>
    <message>
        <source>Session %1
Log: %2
Notes: %3
Software: %4%5</source>
        <translation>第 %1 次会话
日志：%2
备注：%3
软件：%4%5</translation>
    </message>
    <message>
        <source>none (simulated)</source>
        <translation>无（仿真）</translation>
    </message>
    <message>
        <source>
Ended: %1</source>
        <translation>
结束于：%1</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>编号</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>产品</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>开始时间 (UTC)</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>结论</translation>
    </message>
    <message>
        <source>Verified</source>
        <translation>验证</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>工位</translation>
    </message>
    <message>
        <source>Temperature: %1</source>
        <translation>温度：%1</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::SignedColumnBox</name>
    <message>
        <source>The column of the file, from 1; negative: that column negated (the axis points the other way)</source>
        <translation>文件中的列号，从 1 开始；负数：该列取反（轴指向相反）</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::StationDialog</name>
    <message>
        <source>Station settings</source>
        <translation>工位设置</translation>
    </message>
    <message>
        <source>Record the stand with every session</source>
        <translation>每次会话记录转台</translation>
    </message>
    <message>
        <source>Gimbal or turntable make</source>
        <translation>框架或转台厂商</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Serial number</source>
        <translation>编号</translation>
    </message>
    <message>
        <source>Encoder resolution</source>
        <translation>编码器分辨率</translation>
    </message>
    <message>
        <source>Calibration certificate</source>
        <translation>校准证书</translation>
    </message>
    <message>
        <source>Issued</source>
        <translation>签发日期</translation>
    </message>
    <message>
        <source>Due</source>
        <translation>有效期至</translation>
    </message>
    <message>
        <source>The stand this workstation calibrates on. Each session archives it; a session after the certificate&apos;s due date is flagged in its verdict, and rejected when the acceptance limits say reject_overdue_certificate.</source>
        <translation>本工位标定所用的转台。每次会话都将其存入档案；证书过期后的会话会在结论中标记，验收限值设定 reject_overdue_certificate 时判为不合格。</translation>
    </message>
    <message>
        <source>No stand is recorded: sessions carry no certificate to judge.</source>
        <translation>不记录转台：会话没有可判定的证书。</translation>
    </message>
    <message>
        <source>Certificate %1: valid on %2 (due %3)</source>
        <translation>证书 %1：%2 有效（有效期至 %3）</translation>
    </message>
    <message>
        <source>Certificate %1: overdue on %2 (due %3)</source>
        <translation>证书 %1：%2 已过期（有效期至 %3）</translation>
    </message>
    <message>
        <source>Certificate %1: not yet issued on %2 (issued %3)</source>
        <translation>证书 %1：%2 尚未签发（签发日期 %3）</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::UnitHistoryView</name>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>会话数</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>Std. dev.</source>
        <translation>标准差</translation>
    </message>
    <message>
        <source>Mean 1σ</source>
        <translation>平均 1σ</translation>
    </message>
    <message>
        <source>Std. dev. / 1σ</source>
        <translation>标准差 / 1σ</translation>
    </message>
    <message>
        <source>Outliers (session)</source>
        <translation>异常值（会话）</translation>
    </message>
    <message>
        <source>The archive holds no unit yet.</source>
        <translation>档案中尚无产品。</translation>
    </message>
    <message>
        <source>No archive open.</source>
        <translation>未打开档案。</translation>
    </message>
    <message>
        <source>The history of %1 cannot be read: %2</source>
        <translation>无法读取 %1 的标定历史：%2</translation>
    </message>
    <message>
        <source>%1 has no finished session with an estimate.</source>
        <translation>%1 没有已结束且带估计值的会话。</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n session(s), %2 accepted, %3 to %4</source>
        <translation>
            <numerusform>%1：%n 次会话，%2 次验收合格，%3 至 %4</numerusform>
        </translation>
    </message>
    <message>
        <source>Unit</source>
        <comment>the RINS unit whose history is shown</comment>
        <translation>产品</translation>
    </message>
    <message>
        <source>Unit</source>
        <comment>of measure</comment>
        <translation>单位</translation>
    </message>
    <message>
        <source>Date</source>
        <comment>plot the history against the session date</comment>
        <translation>日期</translation>
    </message>
    <message>
        <source>Temperature</source>
        <comment>plot the history against the session temperature</comment>
        <translation>温度</translation>
    </message>
    <message>
        <source>Against temperature: each accepted session at its mean temperature, heating and cooling apart, with the thermal model fitted over them and its 1σ band.</source>
        <translation>按温度：每次验收合格会话绘于其平均温度处，升温与降温分别标示，并绘出在这些会话上拟合的温度模型及其 1σ 带。</translation>
    </message>
    <message>
        <source>Thermal report…</source>
        <translation>温度模型报告…</translation>
    </message>
    <message>
        <source>A PDF of the unit&apos;s thermal model: the campaign, the coefficients with their sigma, the outliers, the hysteresis and the main parameters&apos; plots.</source>
        <translation>产品温度模型的 PDF 报告：温度试验、温度系数及其 σ、异常值、迟滞，以及主要参数的曲线。</translation>
    </message>
    <message>
        <source>Against</source>
        <comment>what the history is plotted against: date or temperature</comment>
        <translation>横轴</translation>
    </message>
    <message>
        <source>Thermal report</source>
        <translation>温度模型报告</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message numerus="yes">
        <source>No curve: the accepted sessions with a temperature are at %n plateau(s); a thermal model needs two at least, %1 °C apart or more.</source>
        <translation>
            <numerusform>无曲线：有温度的验收合格会话只在 %n 个温度点上；温度模型至少需要两个相差 %1 °C 以上的温度点。</numerusform>
        </translation>
    </message>
    <message>
        <source>No curve: %1</source>
        <translation>无曲线：%1</translation>
    </message>
    <message numerus="yes">
        <source>Thermal model over %n session(s) from %1 to %2 °C (%3 heating, %4 cooling).</source>
        <translation>
            <numerusform>温度模型基于 %n 次会话，温度 %1 至 %2 °C（升温 %3 次，降温 %4 次）。</numerusform>
        </translation>
    </message>
    <message>
        <source>This parameter is not in the model: a session has no sigma for it.</source>
        <translation>该参数不在模型中：有会话没有它的 σ。</translation>
    </message>
    <message>
        <source>Order %1; at %2 °C %3 ± %4 %5; c1 = %6 ± %7 %5/°C.</source>
        <translation>%1 阶；%2 °C 时为 %3 ± %4 %5；c1 = %6 ± %7 %5/°C。</translation>
    </message>
    <message>
        <source>c2 = %1 ± %2 %3/°C².</source>
        <translation>c2 = %1 ± %2 %3/°C²。</translation>
    </message>
    <message numerus="yes">
        <source>%n accepted session(s) without a temperature left out.</source>
        <translation>
            <numerusform>%n 次无温度的验收合格会话未计入。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n accepted session(s) without a sigma left out.</source>
        <translation>
            <numerusform>%n 次无 σ 的验收合格会话未计入。</numerusform>
        </translation>
    </message>
    <message>
        <source>No unit shown.</source>
        <translation>未显示任何产品。</translation>
    </message>
    <message>
        <source>The model&apos;s value of the parameter, with its 1σ, at this temperature.</source>
        <translation>温度模型在此温度下给出的参数值及其 1σ。</translation>
    </message>
    <message>
        <source>At %1 °C: %2 ± %3 %4.</source>
        <translation>%1 °C 时为 %2 ± %3 %4。</translation>
    </message>
    <message>
        <source>(extrapolated)</source>
        <translation>（外推）</translation>
    </message>
    <message>
        <source>Flagged by the chart (session)</source>
        <translation>控制图标记（会话）</translation>
    </message>
    <message numerus="yes">
        <source>Control chart: no limits yet; they come from the first %1 accepted sessions, %n more needed.</source>
        <translation>
            <numerusform>控制图：尚无控制限；控制限取自前 %1 次验收合格会话，还需 %n 次。</numerusform>
        </translation>
    </message>
    <message>
        <source>Control chart: no limits; the first %1 accepted sessions have neither scatter nor a 1σ.</source>
        <translation>控制图：无控制限；前 %1 次验收合格会话既没有离散，也没有 1σ。</translation>
    </message>
    <message>
        <source>Control chart: centre %1, 3σ limits %2 to %3 %4 from the first %5 accepted sessions; EWMA λ %6, L %7. %8</source>
        <translation>控制图：中心线 %1，3σ 控制限 %2 至 %3 %4，取自前 %5 次验收合格会话；EWMA λ %6，L %7。%8</translation>
    </message>
    <message>
        <source>No session flagged.</source>
        <translation>没有会话被标记。</translation>
    </message>
    <message>
        <source>Flagged: session(s) %1 (the ringed points; hover one for its rules).</source>
        <translation>被标记的会话：%1（图中圈出的点；鼠标悬停可查看违反的规则）。</translation>
    </message>
    <message>
        <source>Over the accepted sessions, outliers left out. An outlier lies more than %1 robust standard deviations from the median. Std. dev. / 1σ near 1: the sigmas are honest and the unit is stable between sessions. Flagged by the chart: the sessions whose estimate broke a rule of the parameter&apos;s control chart.</source>
        <translation>统计范围为验收合格的会话，异常值除外。异常值指偏离中位数超过 %1 个稳健标准差的估计值。标准差 / 1σ 接近 1：σ 可信，产品在会话之间稳定。控制图标记：其估计值违反该参数控制图某条规则的会话。</translation>
    </message>
</context>
<context>
    <name>rinscal::ui::VerificationView</name>
    <message>
        <source>a native log (.rlog) or IMU CSV; File › Open log puts the open log here</source>
        <translation>原生日志 (.rlog) 或 IMU CSV；“文件 › 打开日志”会将已打开的日志放在此处</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览……</translation>
    </message>
    <message>
        <source>Verify</source>
        <translation>验证</translation>
    </message>
    <message>
        <source>Navigate the log freely with the parameters and without, and compare</source>
        <translation>分别在补偿和不补偿参数的情况下对日志进行纯惯性导航并比较</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Report...</source>
        <translation>报告……</translation>
    </message>
    <message>
        <source>With the parameters</source>
        <translation>补偿后</translation>
    </message>
    <message>
        <source>Uncompensated</source>
        <translation>未补偿</translation>
    </message>
    <message>
        <source>Log:</source>
        <translation>日志：</translation>
    </message>
    <message>
        <source>Parameters:</source>
        <translation>参数：</translation>
    </message>
    <message>
        <source>Limits:</source>
        <translation>限值：</translation>
    </message>
    <message>
        <source>Navigating: %1 h of the log done...</source>
        <translation>正在导航：已完成日志的 %1 h……</translation>
    </message>
    <message>
        <source>Log to verify with</source>
        <translation>用于验证的日志</translation>
    </message>
    <message>
        <source>Logs (*.rlog *.csv);;All files (*)</source>
        <translation>日志 (*.rlog *.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Verification report</source>
        <translation>验证报告</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>档案</translation>
    </message>
    <message>
        <source>Verification by free inertial navigation: a log of hours on the static base with the rotation modulation running (rinscal --batch --simulate --scenario verification.json writes one), navigated without position updates.</source>
        <translation>纯惯性导航验证：在静止基座上、旋转调制运行状态下记录数小时的日志（rinscal --batch --simulate --scenario verification.json 可生成一个），在无位置更新的情况下进行导航。</translation>
    </message>
    <message>
        <source>session %1</source>
        <translation>第 %1 次会话</translation>
    </message>
    <message>
        <source>the results shown</source>
        <translation>当前显示的结果</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>, unit %1</source>
        <translation>，产品 %1</translation>
    </message>
    <message>
        <source>Results shown: %1%2</source>
        <translation>当前显示的结果：%1%2</translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation>文件：%1</translation>
    </message>
    <message>
        <source>Choose a parameters file (rinscal-params/1)...</source>
        <translation>选择参数文件 (rinscal-params/1)……</translation>
    </message>
    <message>
        <source>Parameters to verify</source>
        <translation>待验证的参数</translation>
    </message>
    <message>
        <source>Parameter sets (*.json);;All files (*)</source>
        <translation>参数组 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Choose the log to navigate.</source>
        <translation>请选择要导航的日志。</translation>
    </message>
    <message>
        <source>Choose the parameters to verify: run or open a calibration, or a parameters file.</source>
        <translation>请选择待验证的参数：运行或打开一次标定，或选择参数文件。</translation>
    </message>
    <message>
        <source>Cannot verify</source>
        <translation>无法验证</translation>
    </message>
    <message>
        <source>Navigating...</source>
        <translation>正在导航……</translation>
    </message>
    <message>
        <source>Cancelled after %1 h of the log.</source>
        <translation>已在日志的 %1 h 处取消。</translation>
    </message>
    <message>
        <source>Radial error growth (nmi/h)</source>
        <translation>径向误差增长率 (nmi/h)</translation>
    </message>
    <message>
        <source>Noise-limited expectation (nmi/h)</source>
        <translation>噪声极限期望值 (nmi/h)</translation>
    </message>
    <message>
        <source>Largest radial error (m)</source>
        <translation>最大径向误差 (m)</translation>
    </message>
    <message>
        <source>Final radial error (m)</source>
        <translation>终点径向误差 (m)</translation>
    </message>
    <message>
        <source>Final heading error (arcsec)</source>
        <translation>终点航向误差 (arcsec)</translation>
    </message>
    <message>
        <source>Largest heading error (arcsec)</source>
        <translation>最大航向误差 (arcsec)</translation>
    </message>
    <message>
        <source>, archived with session %1</source>
        <translation>，已随第 %1 次会话归档</translation>
    </message>
    <message>
        <source>%1: %2 h at %3 Hz, aligned on %4 s, then %5 h of free navigation with %6. Sensor noise of the expectation: ARW %7 deg/√h (%8), VRW %9 ug/√Hz (%10).</source>
        <translation>%1：%2 h，采样率 %3 Hz，用 %4 s 对准，随后以%6进行 %5 h 纯惯性导航。期望值所用传感器噪声：ARW %7 deg/√h（%8），VRW %9 ug/√Hz（%10）。</translation>
    </message>
    <message>
        <source>Drift limit (%1): %2 — %3</source>
        <translation>漂移限值（%1）：%2 — %3</translation>
    </message>
    <message>
        <source>ACCEPTED</source>
        <translation>验收合格</translation>
    </message>
    <message>
        <source>REJECTED</source>
        <translation>验收不合格</translation>
    </message>
    <message>
        <source>no verification to report</source>
        <translation>无可报告的验证</translation>
    </message>
    <message>
        <source>With the calibration&apos;s uncertainty (nmi/h)</source>
        <translation>计入标定不确定度的期望值 (nmi/h)</translation>
    </message>
</context>
</TS>
