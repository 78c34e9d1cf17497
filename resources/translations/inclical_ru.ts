<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU">
<context>
    <name>Absent</name>
    <message>
        <source>not given</source>
        <translation>не указано</translation>
    </message>
    <message>
        <source>not reported by the probe</source>
        <translation>прибор не сообщает</translation>
    </message>
    <message>
        <source>no frames yet</source>
        <translation>кадров ещё нет</translation>
    </message>
    <message>
        <source>undefined (vertical)</source>
        <translation>не определён (вертикаль)</translation>
    </message>
    <message>
        <source>not read</source>
        <translation>не снят</translation>
    </message>
    <message>
        <source>no quadrant reading</source>
        <translation>нет отсчёта квадранта</translation>
    </message>
    <message>
        <source>no limb reading</source>
        <translation>нет отсчёта лимба</translation>
    </message>
    <message>
        <source>not in the fit</source>
        <translation>не входит в подгонку</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>не записано</translation>
    </message>
    <message>
        <source>no verification</source>
        <translation>проверки не было</translation>
    </message>
    <message>
        <source>not in this calibration</source>
        <translation>нет в этой калибровке</translation>
    </message>
    <message>
        <source>whole calibration</source>
        <translation>вся калибровка</translation>
    </message>
    <message>
        <source>not issued yet</source>
        <translation>ещё не выдан</translation>
    </message>
    <message>
        <source>not issued</source>
        <translation>не выдан</translation>
    </message>
    <message>
        <source>no mark</source>
        <translation>без метки</translation>
    </message>
    <message>
        <source>no link</source>
        <translation>нет связи</translation>
    </message>
</context>
<context>
    <name>CapturePage</name>
    <message>
        <source>Set the stand</source>
        <translation>Установите стенд</translation>
    </message>
    <message>
        <source>Zenith / sweep dial:</source>
        <translation>Зенитный лимб (угол поворота):</translation>
    </message>
    <message>
        <source>Azimuth limb:</source>
        <translation>Азимутальный лимб:</translation>
    </message>
    <message>
        <source>Toolface mark:</source>
        <translation>Метка отклонителя:</translation>
    </message>
    <message>
        <source>Zenith angle to set on the stand&apos;s zenith (sweep) dial, in degrees: 0° is the probe pointing straight down, 90° horizontal</source>
        <translation>Зенитный угол, который нужно установить на зенитном лимбе стенда, в градусах: 0° — прибор направлен вертикально вниз, 90° — горизонтально</translation>
    </message>
    <message>
        <source>Azimuth to set on the stand&apos;s azimuth limb, in degrees from the limb&apos;s zero; set it precisely — the magnetometer calibration relies on it</source>
        <translation>Азимут, который нужно установить на азимутальном лимбе стенда, в градусах от нуля лимба; устанавливайте точно — на него опирается калибровка магнитометров</translation>
    </message>
    <message>
        <source>Toolface (rotation of the probe about its own axis) to set on the toolface mark, in degrees</source>
        <translation>Угол отклонителя (поворот прибора вокруг своей оси), который нужно установить по метке отклонителя, в градусах</translation>
    </message>
    <message>
        <source>Live readout</source>
        <translation>Текущие показания</translation>
    </message>
    <message>
        <source>Zenith:</source>
        <translation>Зенит:</translation>
    </message>
    <message>
        <source>The probe&apos;s zenith angle now, from its accelerometers, in degrees (0° = vertical, down)</source>
        <translation>Текущий зенитный угол прибора по акселерометрам, в градусах (0° — вертикально вниз)</translation>
    </message>
    <message>
        <source>Azimuth:</source>
        <translation>Азимут:</translation>
    </message>
    <message>
        <source>The probe&apos;s magnetic azimuth now, in degrees clockwise from magnetic north; undefined when the probe is vertical</source>
        <translation>Текущий магнитный азимут прибора, в градусах по часовой стрелке от магнитного севера; не определён, когда прибор вертикален</translation>
    </message>
    <message>
        <source>Toolface:</source>
        <translation>Отклонитель:</translation>
    </message>
    <message>
        <source>The probe&apos;s rotation about its axis now, in degrees; undefined when the probe is vertical</source>
        <translation>Текущий поворот прибора вокруг своей оси (отклонитель), в градусах; не определён, когда прибор вертикален</translation>
    </message>
    <message>
        <source>Temperature:</source>
        <translation>Температура:</translation>
    </message>
    <message>
        <source>The probe&apos;s internal temperature, in °C</source>
        <translation>Температура внутри прибора, °C</translation>
    </message>
    <message>
        <source>dashed grey: asked · blue: live</source>
        <translation>серый пунктир: задано · синий: текущее</translation>
    </message>
    <message>
        <source>Zenith on the quadrant:</source>
        <translation>Зенит по квадранту:</translation>
    </message>
    <message>
        <source>enter</source>
        <translation>введите</translation>
    </message>
    <message>
        <source>The zenith angle read on the quadrant (the reference level) at this verification position, in degrees</source>
        <translation>Зенитный угол, считанный с квадранта (эталонного уровня) в этом контрольном положении, в градусах</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Назад</translation>
    </message>
    <message>
        <source>Move the stand (simulator)</source>
        <translation>Повернуть стенд (имитатор)</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Записать</translation>
    </message>
    <message>
        <source>Capture anyway…</source>
        <translation>Записать всё равно…</translation>
    </message>
    <message>
        <source>Redo the last capture</source>
        <translation>Переснять последнее</translation>
    </message>
    <message>
        <source>Skip</source>
        <translation>Пропустить</translation>
    </message>
    <message>
        <source>Finish: go to solve</source>
        <translation>Завершить: к расчёту</translation>
    </message>
    <message>
        <source>Capture automatically when still</source>
        <translation>Записывать автоматически при неподвижности</translation>
    </message>
    <message>
        <source>Stage 1 — accelerometers</source>
        <translation>Этап 1 — акселерометры</translation>
    </message>
    <message>
        <source>Stage 2 — magnetometers</source>
        <translation>Этап 2 — магнитометры</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>Проверка</translation>
    </message>
    <message>
        <source>{0}: position {1} ({2} of {3})</source>
        <translation>{0}: положение {1} ({2} из {3})</translation>
    </message>
    <message>
        <source>90° (horizontal, by the quadrant)</source>
        <translation>90° (горизонтально, по квадранту)</translation>
    </message>
    <message>
        <source>{0:.0f}° (precisely)</source>
        <translation>{0:.0f}° (точно)</translation>
    </message>
    <message>
        <source>rotate to ≈ {0:.0f}°</source>
        <translation>повернуть до ≈ {0:.0f}°</translation>
    </message>
    <message>
        <source>Tool horizontal (set it with the quadrant). Rotate the tool about its axis to the toolface below.</source>
        <translation>Прибор горизонтально (выставить по квадранту). Поверните прибор вокруг оси до указанного угла отклонителя.</translation>
    </message>
    <message>
        <source>Toolface mark {0:.0f}°; sweep the zenith dial in the zenith plane to the value below.</source>
        <translation>Метка отклонителя {0:.0f}°; поверните зенитный лимб в зенитной плоскости до указанного значения.</translation>
    </message>
    <message>
        <source>Set the zenith, then the azimuth limb precisely, then the toolface mark.</source>
        <translation>Установите зенит, затем точно азимутальный лимб, затем метку отклонителя.</translation>
    </message>
    <message>
        <source>A position not used for calibration: set it, then read the zenith on the quadrant and enter it below.</source>
        <translation>Положение, не участвующее в калибровке: установите его, снимите зенит по квадранту и введите ниже.</translation>
    </message>
    <message>
        <source>Readout from the preliminary calibration (stage 1).</source>
        <translation>Показания по предварительной калибровке (этап 1).</translation>
    </message>
    <message>
        <source>Calibrated readout.</source>
        <translation>Показания по калибровке.</translation>
    </message>
    <message>
        <source>Rough readout (not yet calibrated): a few degrees off is normal.</source>
        <translation>Грубые показания (калибровки ещё нет): расхождение в несколько градусов нормально.</translation>
    </message>
    <message>
        <source>Probe link {0} — capture waits; everything captured is saved.</source>
        <translation>Связь с прибором: {0} — запись ждёт; всё записанное сохранено.</translation>
    </message>
    <message>
        <source>Still. {0}</source>
        <translation>Неподвижен. {0}</translation>
    </message>
    <message>
        <source>Still, but not at the asked position — see below</source>
        <translation>Неподвижен, но не в заданном положении — см. ниже</translation>
    </message>
    <message>
        <source>Still — ready to capture</source>
        <translation>Неподвижен — можно записывать</translation>
    </message>
    <message>
        <source>Moving — wait until the probe is still</source>
        <translation>Движется — дождитесь неподвижности</translation>
    </message>
    <message>
        <source>Capture anyway</source>
        <translation>Записать всё равно</translation>
    </message>
    <message>
        <source>The position check failed. Why capture anyway? (stored with the position)</source>
        <translation>Проверка положения не пройдена. Почему записать всё равно? (сохраняется с положением)</translation>
    </message>
    <message>
        <source>A reason is needed to override the position check.</source>
        <translation>Чтобы обойти проверку положения, укажите причину.</translation>
    </message>
</context>
<context>
    <name>Check</name>
    <message>
        <source>zenith</source>
        <translation>зенит</translation>
    </message>
    <message>
        <source>toolface</source>
        <translation>отклонитель</translation>
    </message>
    <message>
        <source>azimuth</source>
        <translation>азимут</translation>
    </message>
    <message>
        <source>{0} reads ≈ {1:.0f}°, asked {2:.0f}°</source>
        <translation>{0} ≈ {1:.0f}°, задано {2:.0f}°</translation>
    </message>
    <message>
        <source>({0:+.1f}° off)</source>
        <translation>(отклонение {0:+.1f}°)</translation>
    </message>
    <message>
        <source>gravity lies {0:.1f}° out of the plane of the other positions (check the zenith in plane 0, the toolface mark in planes 1–2)</source>
        <translation>вектор тяжести на {0:.1f}° вне плоскости остальных положений (проверьте зенит в плоскости 0, метку отклонителя в плоскостях 1–2)</translation>
    </message>
    <message>
        <source>{0}: the probe is not at the asked attitude: {1}.</source>
        <translation>{0}: прибор не в заданном положении: {1}.</translation>
    </message>
    <message>
        <source>The probe is not at the asked attitude: {0}.</source>
        <translation>Прибор не в заданном положении: {0}.</translation>
    </message>
</context>
<context>
    <name>ConnectPage</name>
    <message>
        <source>Your user may not open {0}. On Linux serial ports belong to the dialout group; add yourself to it once with
    sudo usermod -aG dialout $USER
then log out and in again (or restart the PC) and press Connect.</source>
        <translation>У вашего пользователя нет права открыть {0}. В Linux последовательные порты принадлежат группе dialout; добавьте себя в неё один раз командой
    sudo usermod -aG dialout $USER
затем выйдите из системы и войдите снова (или перезагрузите компьютер) и нажмите «Подключить».</translation>
    </message>
    <message>
        <source>{0} is held by another program (a terminal, another workstation) or your user may not open it: close the other program and press Connect.</source>
        <translation>{0} занят другой программой (терминалом, другим рабочим местом) или у вашего пользователя нет права его открыть: закройте другую программу и нажмите «Подключить».</translation>
    </message>
    <message>
        <source>{0} is in use by another program: close it and press Connect.</source>
        <translation>{0} занят другой программой: закройте её и нажмите «Подключить».</translation>
    </message>
    <message>
        <source>No such port: is the probe&apos;s cable plugged in? Press Refresh to list the ports present now.</source>
        <translation>Такого порта нет: подключён ли кабель прибора? Нажмите «Обновить», чтобы увидеть порты, доступные сейчас.</translation>
    </message>
    <message>
        <source>Connect the probe</source>
        <translation>Подключение прибора</translation>
    </message>
    <message>
        <source>Connect the probe&apos;s cable to the workstation, choose its port and press Connect. Without a probe, use the built-in simulator.</source>
        <translation>Подключите кабель прибора к рабочей станции, выберите порт и нажмите «Подключить». Без прибора используйте встроенный имитатор.</translation>
    </message>
    <message>
        <source>Probe link</source>
        <translation>Связь с прибором</translation>
    </message>
    <message>
        <source>Probe simulator (in this program)</source>
        <translation>Имитатор прибора (в этой программе)</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>Последовательный порт</translation>
    </message>
    <message>
        <source>e.g. /dev/ttyUSB0, COM3 or socket://127.0.0.1:7000</source>
        <translation>например /dev/ttyUSB0, COM3 или socket://127.0.0.1:7000</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Обновить</translation>
    </message>
    <message>
        <source>List the serial ports present now (after plugging in the cable)</source>
        <translation>Показать последовательные порты, доступные сейчас (после подключения кабеля)</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Порт:</translation>
    </message>
    <message>
        <source>Baud rate:</source>
        <translation>Скорость, бод:</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Подключить</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Отключить</translation>
    </message>
    <message>
        <source>Next: session details</source>
        <translation>Далее: данные сеанса</translation>
    </message>
    <message>
        <source>Cannot list the serial ports: {0}</source>
        <translation>Не удаётся получить список последовательных портов: {0}</translation>
    </message>
    <message>
        <source>No serial port found: plug in the probe&apos;s adapter and press Refresh, or type a device path or URL (socket://HOST:PORT).</source>
        <translation>Последовательных портов не найдено: подключите адаптер прибора и нажмите «Обновить» или введите путь к устройству либо URL (socket://HOST:PORT).</translation>
    </message>
    <message>
        <source>{0} serial port(s) found; open the list to choose.</source>
        <translation>Найдено последовательных портов: {0}; выберите из списка.</translation>
    </message>
    <message>
        <source>Enter the serial port (or choose the simulator).</source>
        <translation>Укажите последовательный порт (или выберите имитатор).</translation>
    </message>
    <message>
        <source>Cannot open the probe link: {0}</source>
        <translation>Не удаётся открыть связь с прибором: {0}</translation>
    </message>
    <message>
        <source>Link state: {0}</source>
        <translation>Состояние связи: {0}</translation>
    </message>
</context>
<context>
    <name>DeskWindow</name>
    <message>
        <source>inclical — supervisor&apos;s desk</source>
        <translation>inclical — рабочее место руководителя</translation>
    </message>
    <message>
        <source>Registry: {0}</source>
        <translation>Реестр: {0}</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Рассмотрение</translation>
    </message>
    <message>
        <source>Registry</source>
        <translation>Реестр</translation>
    </message>
</context>
<context>
    <name>DetailsPage</name>
    <message>
        <source>Session details</source>
        <translation>Данные сеанса</translation>
    </message>
    <message>
        <source>Probe and operator</source>
        <translation>Прибор и оператор</translation>
    </message>
    <message>
        <source>Probe model:</source>
        <translation>Модель прибора:</translation>
    </message>
    <message>
        <source>Serial number:</source>
        <translation>Заводской номер:</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>Оператор:</translation>
    </message>
    <message>
        <source>Stand:</source>
        <translation>Стенд:</translation>
    </message>
    <message>
        <source>Stage 1 azimuth limb:</source>
        <translation>Азимутальный лимб этапа 1:</translation>
    </message>
    <message>
        <source>Verification positions after stage 2</source>
        <translation>Проверочные положения после этапа 2</translation>
    </message>
    <message>
        <source>Site and geomagnetic field</source>
        <translation>Место и геомагнитное поле</translation>
    </message>
    <message>
        <source>nT</source>
        <translation>нТл</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>не задано</translation>
    </message>
    <message>
        <source>From the geomagnetic model</source>
        <translation>По геомагнитной модели</translation>
    </message>
    <message>
        <source>Site:</source>
        <translation>Место:</translation>
    </message>
    <message>
        <source>Latitude:</source>
        <translation>Широта:</translation>
    </message>
    <message>
        <source>Longitude:</source>
        <translation>Долгота:</translation>
    </message>
    <message>
        <source>Date (YYYY-MM-DD):</source>
        <translation>Дата (ГГГГ-ММ-ДД):</translation>
    </message>
    <message>
        <source>Total field:</source>
        <translation>Полное поле:</translation>
    </message>
    <message>
        <source>Dip:</source>
        <translation>Наклонение:</translation>
    </message>
    <message>
        <source>Declination:</source>
        <translation>Склонение:</translation>
    </message>
    <message>
        <source>Every capture is written to this file at once; a new file per probe and day (serial, date, counter) unless you choose one</source>
        <translation>Каждая запись сразу сохраняется в этот файл; для каждого прибора и дня — новый файл (номер, дата, счётчик), если вы не выберете свой</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <source>Session file:</source>
        <translation>Файл сеанса:</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Назад</translation>
    </message>
    <message>
        <source>Open and resume…</source>
        <translation>Открыть и продолжить…</translation>
    </message>
    <message>
        <source>Start the calibration</source>
        <translation>Начать калибровку</translation>
    </message>
    <message>
        <source>The azimuth limb&apos;s setting for every stage 1 (accelerometer) position, in degrees; the plan&apos;s default is 45°</source>
        <translation>Установка азимутального лимба для всех положений этапа 1 (акселерометры), в градусах; по плану — 45°</translation>
    </message>
    <message>
        <source>The calibration stand&apos;s name or inventory number (printed on the certificate)</source>
        <translation>Название или инвентарный номер калибровочного стенда (печатается в сертификате)</translation>
    </message>
    <message>
        <source>The site&apos;s geographic latitude in degrees, north positive (for the geomagnetic model)</source>
        <translation>Географическая широта места, в градусах, север положителен (для геомагнитной модели)</translation>
    </message>
    <message>
        <source>The site&apos;s geographic longitude in degrees, east positive (for the geomagnetic model)</source>
        <translation>Географическая долгота места, в градусах, восток положителен (для геомагнитной модели)</translation>
    </message>
    <message>
        <source>Magnitude of the Earth&apos;s magnetic field at the stand, in nanotesla (nT); the magnetometers are scaled to it</source>
        <translation>Модуль магнитного поля Земли на стенде, в нанотеслах (нТл); по нему масштабируются магнитометры</translation>
    </message>
    <message>
        <source>Magnetic dip (inclination): the field&apos;s angle below the horizontal, in degrees; positive in the northern hemisphere</source>
        <translation>Магнитное наклонение: угол поля ниже горизонта, в градусах; положительно в северном полушарии</translation>
    </message>
    <message>
        <source>Magnetic declination: the angle from true north to magnetic north, in degrees, east positive</source>
        <translation>Магнитное склонение: угол от истинного севера до магнитного, в градусах, восточное положительно</translation>
    </message>
    <message>
        <source>Cannot look up the field: {0} is not a date YYYY-MM-DD.</source>
        <translation>Поле по модели не найти: {0} — не дата ГГГГ-ММ-ДД.</translation>
    </message>
    <message>
        <source>Cannot look up the field: {0}</source>
        <translation>Не удаётся получить поле: {0}</translation>
    </message>
    <message>
        <source>No geomagnetic model is installed; enter the lab&apos;s values.</source>
        <translation>Геомагнитная модель не установлена; введите значения лаборатории.</translation>
    </message>
    <message>
        <source>Values from {0} for {1}; edit them if the lab has better ones.</source>
        <translation>Значения по {0} на {1}; исправьте, если у лаборатории есть точнее.</translation>
    </message>
    <message>
        <source>Session file</source>
        <translation>Файл сеанса</translation>
    </message>
    <message>
        <source>Sessions (*.session.json *.json)</source>
        <translation>Сеансы (*.session.json *.json)</translation>
    </message>
    <message>
        <source>Cannot write the session file: {0}</source>
        <translation>Не удаётся записать файл сеанса: {0}</translation>
    </message>
    <message>
        <source>Cannot resume: {0}</source>
        <translation>Не удаётся продолжить: {0}</translation>
    </message>
    <message>
        <source>Open a session</source>
        <translation>Открыть сеанс</translation>
    </message>
</context>
<context>
    <name>ExportPage</name>
    <message>
        <source>Export</source>
        <translation>Экспорт</translation>
    </message>
    <message>
        <source>Writes calibration.json into a new folder of its own (serial, date, counter) under the folder below; when the calibration is accepted, also the session and the draft certificate (certificate.pdf), and registers it for the supervisor&apos;s approval.</source>
        <translation>Записывает calibration.json в новую отдельную папку (заводской номер, дата, счётчик) внутри указанной ниже; если калибровка принята — также сеанс и проект сертификата (certificate.pdf) и регистрирует её на утверждение руководителем.</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <source>Calibrations folder:</source>
        <translation>Папка калибровок:</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Назад</translation>
    </message>
    <message>
        <source>Export folder</source>
        <translation>Папка экспорта</translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation>Экспорт…</translation>
    </message>
    <message>
        <source>Done: the calibration and its certificate are in {0}.</source>
        <translation>Готово: калибровка и сертификат в {0}.</translation>
    </message>
    <message>
        <source>calibration.json is in {0}, marked not accepted; no certificate was issued (the quality gates failed).</source>
        <translation>calibration.json записан в {0} с отметкой «не принята»; сертификат не выдан (не пройдены критерии качества).</translation>
    </message>
    <message>
        <source>Not registered: {0}</source>
        <translation>Не зарегистрировано: {0}</translation>
    </message>
    <message>
        <source>The registry is out of reach ({0}); the registration is pending: run inclical registry sync {1} when it is back.</source>
        <translation>Реестр недоступен ({0}); регистрация отложена: когда он снова будет доступен, выполните inclical registry sync {1}.</translation>
    </message>
    <message>
        <source>Registered as pending review.</source>
        <translation>Зарегистрировано, ожидает утверждения.</translation>
    </message>
    <message>
        <source>Export failed: {0}</source>
        <translation>Ошибка экспорта: {0}</translation>
    </message>
</context>
<context>
    <name>Folders</name>
    <message>
        <source>Folder not writable</source>
        <translation>В папку нельзя записать</translation>
    </message>
    <message>
        <source>The workstation cannot write to the folder
{0}

{1}.

Choose another folder (Browse…), or ask the PC&apos;s administrator for write access to this one. Nothing was written.</source>
        <translation>Программа не может записать в папку
{0}

{1}.

Выберите другую папку (Обзор…) или попросите администратора компьютера дать право записи в эту. Ничего не записано.</translation>
    </message>
</context>
<context>
    <name>Link</name>
    <message>
        <source>connecting</source>
        <translation>подключение</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>данные идут</translation>
    </message>
    <message>
        <source>stalled (no frames)</source>
        <translation>нет кадров</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>отключён</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>переподключение</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>закрыт</translation>
    </message>
</context>
<context>
    <name>LivePlots</name>
    <message>
        <source>Raw channels (counts)</source>
        <translation>Каналы, отсчёты АЦП</translation>
    </message>
    <message>
        <source>|g| and |b| (counts)</source>
        <translation>|g| и |b|, отсчёты АЦП</translation>
    </message>
    <message>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
</context>
<context>
    <name>LogDock</name>
    <message>
        <source>CRITICAL</source>
        <translation>КРИТИЧЕСКАЯ ОШИБКА</translation>
    </message>
    <message>
        <source>ERROR</source>
        <translation>ОШИБКА</translation>
    </message>
    <message>
        <source>WARNING</source>
        <translation>ПРЕДУПРЕЖДЕНИЕ</translation>
    </message>
    <message>
        <source>INFO</source>
        <translation>СВЕДЕНИЯ</translation>
    </message>
    <message>
        <source>(traceback in the log file)</source>
        <translation>(трассировка — в файле журнала)</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>inclical — inclinometer calibration</source>
        <translation>inclical — калибровка инклинометров</translation>
    </message>
    <message>
        <source>1. Probe connection</source>
        <translation>1. Подключение прибора</translation>
    </message>
    <message>
        <source>2. Session details</source>
        <translation>2. Данные сеанса</translation>
    </message>
    <message>
        <source>3. Positions</source>
        <translation>3. Положения</translation>
    </message>
    <message>
        <source>4. Solve</source>
        <translation>4. Расчёт</translation>
    </message>
    <message>
        <source>5. Results</source>
        <translation>5. Результаты</translation>
    </message>
    <message>
        <source>6. Export</source>
        <translation>6. Экспорт</translation>
    </message>
    <message>
        <source>Probe link log</source>
        <translation>Журнал связи с прибором</translation>
    </message>
    <message>
        <source>Settings not saved: {0}</source>
        <translation>Настройки не сохранены: {0}</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>&amp;Новый сеанс</translation>
    </message>
    <message>
        <source>&amp;Open a session or recording…</source>
        <translation>&amp;Открыть сеанс или запись…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Недавние</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>В&amp;ыход</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Вид</translation>
    </message>
    <message>
        <source>Probe link &amp;log</source>
        <translation>&amp;Журнал связи с прибором</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Язык</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <source>&amp;Manual</source>
        <translation>&amp;Руководство</translation>
    </message>
    <message>
        <source>&amp;About inclical</source>
        <translation>&amp;О программе inclical</translation>
    </message>
    <message>
        <source>About inclical</source>
        <translation>О программе inclical</translation>
    </message>
    <message>
        <source>inclical {0}
Calibration workstation for inclinometer probes (hybrid method).</source>
        <translation>inclical {0}
Рабочее место калибровки инклинометров (гибридный метод).</translation>
    </message>
    <message>
        <source>Settings: {0}
Sessions: {1}
Calibrations: {2}
Log: {3}</source>
        <translation>Настройки: {0}
Сеансы: {1}
Калибровки: {2}
Журнал: {3}</translation>
    </message>
    <message>
        <source>none</source>
        <translation>нет</translation>
    </message>
    <message>
        <source>The workstation speaks {0} from its next start.</source>
        <translation>Язык программы ({0}) сменится при следующем запуске.</translation>
    </message>
    <message>
        <source>Clear the list</source>
        <translation>Очистить список</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>(пока нет)</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Новый сеанс</translation>
    </message>
    <message>
        <source>Open a session or recording</source>
        <translation>Открыть сеанс или запись</translation>
    </message>
    <message>
        <source>Sessions and recordings (*.session.json *.json *.inclrec);;Sessions (*.session.json *.json);;Recordings (*.inclrec)</source>
        <translation>Сеансы и записи (*.session.json *.json *.inclrec);;Сеансы (*.session.json *.json);;Записи (*.inclrec)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Открыть</translation>
    </message>
    <message>
        <source>Wait for the solve or export to end (or cancel it) before opening another session.</source>
        <translation>Дождитесь окончания расчёта или экспорта (или отмените его), прежде чем открывать другой сеанс.</translation>
    </message>
    <message>
        <source>{0} is not there any more (moved or deleted); it is taken off the recent list.</source>
        <translation>{0} больше нет (файл перемещён или удалён); он убран из списка недавних.</translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>Не удаётся открыть сеанс</translation>
    </message>
    <message>
        <source>Cannot open the recording</source>
        <translation>Не удаётся открыть запись</translation>
    </message>
    <message>
        <source>Cannot replay the recording</source>
        <translation>Не удаётся воспроизвести запись</translation>
    </message>
    <message>
        <source>Recording replayed</source>
        <translation>Запись воспроизведена</translation>
    </message>
    <message>
        <source>{0}

The captures so far are in {1}; connect the probe to capture the rest.</source>
        <translation>{0}

Записанные положения — в {1}; подключите прибор, чтобы записать остальные.</translation>
    </message>
    <message>
        <source>Replayed {0} into {1}.</source>
        <translation>Запись {0} воспроизведена в {1}.</translation>
    </message>
    <message>
        <source>{0} — inclical</source>
        <translation>{0} — inclical</translation>
    </message>
    <message>
        <source>Simulator operator</source>
        <translation>Оператор имитатора</translation>
    </message>
    <message>
        <source>Probe: {0}</source>
        <translation>Прибор: {0}</translation>
    </message>
    <message>
        <source>Quit before the export of the session {0}?</source>
        <translation>Выйти, не выполнив экспорт сеанса {0}?</translation>
    </message>
    <message>
        <source>Quit inclical?</source>
        <translation>Выйти из inclical?</translation>
    </message>
    <message>
        <source>Quit in the middle of the session {0} ({1} of {2} positions captured)?</source>
        <translation>Выйти посреди сеанса {0} (записано положений: {1} из {2})?</translation>
    </message>
    <message>
        <source>Every capture is already saved in the session file; File ▸ Open recent resumes it at the first missing position.</source>
        <translation>Все записи уже сохранены в файле сеанса; «Файл ▸ Недавние» продолжит его с первого незаписанного положения.</translation>
    </message>
    <message>
        <source>The solve running now is cancelled; solve again after resuming.</source>
        <translation>Идущий расчёт будет отменён; после возобновления запустите расчёт снова.</translation>
    </message>
    <message>
        <source>The export running now is cancelled; export again after resuming.</source>
        <translation>Идущий экспорт будет отменён; после возобновления выполните экспорт снова.</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Выйти</translation>
    </message>
</context>
<context>
    <name>ManualDialog</name>
    <message>
        <source>inclical manual</source>
        <translation>Руководство inclical</translation>
    </message>
    <message>
        <source>The manual cannot be read: {0}</source>
        <translation>Не удаётся прочитать руководство: {0}</translation>
    </message>
</context>
<context>
    <name>ProbeView</name>
    <message>
        <source>Zenith (side view)</source>
        <translation>Зенит (вид сбоку)</translation>
    </message>
    <message>
        <source>Azimuth (top view)</source>
        <translation>Азимут (вид сверху)</translation>
    </message>
    <message>
        <source>Toolface (looking downhole)</source>
        <translation>Отклонитель (вдоль оси)</translation>
    </message>
    <message>
        <source>N</source>
        <translation>С</translation>
    </message>
    <message>
        <source>high side</source>
        <translation>верх</translation>
    </message>
</context>
<context>
    <name>ProgressGrid</name>
    <message>
        <source>A plane 0</source>
        <translation>А, плоскость 0</translation>
    </message>
    <message>
        <source>A plane 1</source>
        <translation>А, плоскость 1</translation>
    </message>
    <message>
        <source>A plane 2</source>
        <translation>А, плоскость 2</translation>
    </message>
    <message>
        <source>Magnetometers</source>
        <translation>Магнитометры</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>Проверка</translation>
    </message>
</context>
<context>
    <name>RegistryBrowser</name>
    <message>
        <source>serial</source>
        <translation>заводской номер</translation>
    </message>
    <message>
        <source>from YYYY-MM-DD</source>
        <translation>с ГГГГ-ММ-ДД</translation>
    </message>
    <message>
        <source>to YYYY-MM-DD</source>
        <translation>по ГГГГ-ММ-ДД</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>оператор</translation>
    </message>
    <message>
        <source>any status</source>
        <translation>любой статус</translation>
    </message>
    <message>
        <source>pending</source>
        <translation>ожидает</translation>
    </message>
    <message>
        <source>approved</source>
        <translation>утверждена</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>отклонена</translation>
    </message>
    <message>
        <source>superseded</source>
        <translation>заменён</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Найти</translation>
    </message>
    <message>
        <source>change since the previous calibration / limit</source>
        <translation>изменение с предыдущей калибровки / предел</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>калибровка</translation>
    </message>
    <message>
        <source>Choose a calibration in the list to plot its probe&apos;s drift</source>
        <translation>Выберите калибровку в списке, чтобы увидеть дрейф её прибора</translation>
    </message>
    <message>
        <source>accelerometer bias</source>
        <translation>смещение акселерометров</translation>
    </message>
    <message>
        <source>accelerometer scale</source>
        <translation>масштаб акселерометров</translation>
    </message>
    <message>
        <source>accelerometer non-orthogonality</source>
        <translation>неортогональность акселерометров</translation>
    </message>
    <message>
        <source>magnetometer bias</source>
        <translation>смещение магнитометров</translation>
    </message>
    <message>
        <source>magnetometer scale</source>
        <translation>масштаб магнитометров</translation>
    </message>
    <message>
        <source>magnetometer non-orthogonality</source>
        <translation>неортогональность магнитометров</translation>
    </message>
    <message>
        <source>verification zenith error</source>
        <translation>погрешность проверки по зениту</translation>
    </message>
    <message>
        <source>verification azimuth error</source>
        <translation>погрешность проверки по азимуту</translation>
    </message>
    <message>
        <source>No registry is open.</source>
        <translation>Реестр не открыт.</translation>
    </message>
    <message>
        <source>unchanged</source>
        <translation>не изменены</translation>
    </message>
    <message>
        <source>CHANGED: {0}</source>
        <translation>ИЗМЕНЁН: {0}</translation>
    </message>
    <message>
        <source>missing: {0}</source>
        <translation>отсутствует: {0}</translation>
    </message>
    <message>
        <source>not on this workstation</source>
        <translation>не на этом рабочем месте</translation>
    </message>
    <message>
        <source>model</source>
        <translation>модель</translation>
    </message>
    <message>
        <source>status</source>
        <translation>статус</translation>
    </message>
    <message>
        <source>certificate</source>
        <translation>сертификат</translation>
    </message>
    <message>
        <source>calibrated (UTC)</source>
        <translation>дата калибровки (UTC)</translation>
    </message>
    <message>
        <source>workstation</source>
        <translation>рабочее место</translation>
    </message>
    <message>
        <source>files</source>
        <translation>файлы</translation>
    </message>
    <message>
        <source>Drift of probe {0} #{1} over {2} calibrations</source>
        <translation>Дрейф прибора {0} № {1}, калибровок: {2}</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>предел</translation>
    </message>
    <message>
        <source>stand azimuth offset Δα, °</source>
        <translation>смещение нуля азимута стенда Δα, °</translation>
    </message>
    <message>
        <source>accelerometers</source>
        <translation>акселерометры</translation>
    </message>
    <message>
        <source>magnetometers</source>
        <translation>магнитометры</translation>
    </message>
    <message>
        <source>verification error</source>
        <translation>погрешность проверки</translation>
    </message>
    <message>
        <source>bias</source>
        <translation>смещение</translation>
    </message>
    <message>
        <source>scale</source>
        <translation>масштаб</translation>
    </message>
    <message>
        <source>non-orthogonality</source>
        <translation>неортогональность</translation>
    </message>
    <message>
        <source>zenith, °</source>
        <translation>зенит, °</translation>
    </message>
    <message>
        <source>azimuth, °</source>
        <translation>азимут, °</translation>
    </message>
    <message>
        <source>previous calibration without verification</source>
        <translation>предыдущая калибровка без проверки</translation>
    </message>
    <message>
        <source>no verification error defined</source>
        <translation>погрешность проверки не определена</translation>
    </message>
    <message>
        <source>previous calibration: no verification error defined</source>
        <translation>предыдущая калибровка: погрешность проверки не определена</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>величина</translation>
    </message>
</context>
<context>
    <name>ResultsPage</name>
    <message>
        <source>Results</source>
        <translation>Результаты</translation>
    </message>
    <message>
        <source>Stale: positions were captured after this solve. These results do not include them; solve again before the export.</source>
        <translation>Устарело: после этого расчёта записаны новые положения. Эти результаты их не учитывают; перед экспортом выполните расчёт заново.</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Положение</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Причина</translation>
    </message>
    <message>
        <source>No position was flagged by the quality gates.</source>
        <translation>Критерии качества не отметили ни одного положения.</translation>
    </message>
    <message>
        <source>Redo these positions</source>
        <translation>Переснять эти положения</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>Сводка</translation>
    </message>
    <message>
        <source>Accelerometer nonlinearity</source>
        <translation>Нелинейность акселерометров</translation>
    </message>
    <message>
        <source>Magnetometer nonlinearity</source>
        <translation>Нелинейность магнитометров</translation>
    </message>
    <message>
        <source>{0} axis</source>
        <translation>ось {0}</translation>
    </message>
    <message>
        <source>Residual per position</source>
        <translation>Невязка по положениям</translation>
    </message>
    <message>
        <source>position (plan order)</source>
        <translation>положение (по плану)</translation>
    </message>
    <message>
        <source>Residuals</source>
        <translation>Невязки</translation>
    </message>
    <message>
        <source>Verification errors</source>
        <translation>Погрешности на проверке</translation>
    </message>
    <message>
        <source>verification position</source>
        <translation>проверочное положение</translation>
    </message>
    <message>
        <source>error, °</source>
        <translation>погрешность, °</translation>
    </message>
    <message>
        <source>Zenith
error, °</source>
        <translation>Погрешность
зенита, °</translation>
    </message>
    <message>
        <source>Azimuth
error, °</source>
        <translation>Погрешность
азимута, °</translation>
    </message>
    <message>
        <source>Verification: max |zenith error| {0}, max |azimuth error| {1} ({2} positions)</source>
        <translation>Проверка: макс. |погрешность зенита| {0}, макс. |погрешность азимута| {1} (положений: {2})</translation>
    </message>
    <message>
        <source>zenith</source>
        <comment>plot legend</comment>
        <translation>зенит</translation>
    </message>
    <message>
        <source>normalised projection</source>
        <translation>нормированная проекция</translation>
    </message>
    <message>
        <source>correction, %</source>
        <translation>поправка, %</translation>
    </message>
    <message>
        <source>residual, ×10⁻³ of the unit field</source>
        <translation>невязка, ×10⁻³ единичного поля</translation>
    </message>
    <message>
        <source>fitted</source>
        <translation>в подгонке</translation>
    </message>
    <message>
        <source>suspect</source>
        <translation>подозрительное</translation>
    </message>
    <message>
        <source>azimuth</source>
        <comment>plot legend</comment>
        <translation>азимут</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>Проверка</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Назад</translation>
    </message>
    <message>
        <source>Next: export</source>
        <translation>Далее: экспорт</translation>
    </message>
    <message>
        <source>half-space +</source>
        <translation>полупространство +</translation>
    </message>
    <message>
        <source>half-space −</source>
        <translation>полупространство −</translation>
    </message>
    <message>
        <source>Calibration accepted</source>
        <translation>Калибровка принята</translation>
    </message>
    <message>
        <source>The calibration failed its quality gates</source>
        <translation>Калибровка не прошла критерии качества</translation>
    </message>
    <message>
        <source>Stand azimuth offset Δα: {0:+.3f}°</source>
        <translation>Смещение нуля азимута стенда Δα: {0:+.3f}°</translation>
    </message>
    <message>
        <source>Fitted dip: {0:.3f}°</source>
        <translation>Найденное наклонение: {0:.3f}°</translation>
    </message>
    <message>
        <source>zenith</source>
        <translation>зенита</translation>
    </message>
    <message>
        <source>azimuth</source>
        <translation>азимута</translation>
    </message>
    <message>
        <source>toolface</source>
        <translation>отклонителя</translation>
    </message>
    <message>
        <source>Expanded uncertainty of the {0} (k = 2, rms over attitudes): {1:.3f}°</source>
        <translation>Расширенная неопределённость {0} (k = 2, СКО по положениям): {1:.3f}°</translation>
    </message>
    <message>
        <source>Warning: {0}</source>
        <translation>Предупреждение: {0}</translation>
    </message>
</context>
<context>
    <name>ReviewPage</name>
    <message>
        <source>Open calibration folder…</source>
        <translation>Открыть папку калибровки…</translation>
    </message>
    <message>
        <source>No calibration open</source>
        <translation>Калибровка не открыта</translation>
    </message>
    <message>
        <source>Certificate</source>
        <translation>Сертификат</translation>
    </message>
    <message>
        <source>Raw positions</source>
        <translation>Исходные положения</translation>
    </message>
    <message>
        <source>Decision</source>
        <translation>Решение</translation>
    </message>
    <message>
        <source>your name</source>
        <translation>ваше имя</translation>
    </message>
    <message>
        <source>comment (required to reject), or the reason of a re-issue</source>
        <translation>комментарий (обязателен при отклонении) или причина переиздания</translation>
    </message>
    <message>
        <source>Supervisor</source>
        <translation>Руководитель</translation>
    </message>
    <message>
        <source>Comment</source>
        <translation>Комментарий</translation>
    </message>
    <message>
        <source>Approve and number</source>
        <translation>Утвердить и присвоить номер</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>Отклонить</translation>
    </message>
    <message>
        <source>Re-issue with a new number</source>
        <translation>Переиздать под новым номером</translation>
    </message>
    <message>
        <source>Calibration folder</source>
        <translation>Папка калибровки</translation>
    </message>
    <message>
        <source>No registry: the calibration can be read but not reviewed.</source>
        <translation>Нет реестра: калибровку можно просмотреть, но не утвердить.</translation>
    </message>
    <message>
        <source>Pending review</source>
        <translation>Ожидает утверждения</translation>
    </message>
    <message>
        <source>Approved</source>
        <translation>Утверждена</translation>
    </message>
    <message>
        <source>Rejected</source>
        <translation>Отклонена</translation>
    </message>
    <message>
        <source>certificate {0}, approved by {1}</source>
        <translation>сертификат {0}, утвердил {1}</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>предел</translation>
    </message>
    <message>
        <source>Beyond the probe model&apos;s limits since the previous calibration ({0}):</source>
        <translation>Сверх пределов модели прибора с предыдущей калибровки ({0}):</translation>
    </message>
    <message>
        <source>position</source>
        <translation>положение</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>этап</translation>
    </message>
    <message>
        <source>zenith (nominal)</source>
        <translation>зенит (номинал)</translation>
    </message>
    <message>
        <source>limb azimuth</source>
        <translation>азимут по лимбу</translation>
    </message>
    <message>
        <source>quadrant zenith</source>
        <translation>зенит по квадранту</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>кадры</translation>
    </message>
    <message>
        <source>residual, ×10⁻³</source>
        <translation>невязка, ×10⁻³</translation>
    </message>
    <message>
        <source>suspect</source>
        <translation>подозрительное</translation>
    </message>
    <message>
        <source>accelerometers</source>
        <translation>акселерометры</translation>
    </message>
    <message>
        <source>magnetometers</source>
        <translation>магнитометры</translation>
    </message>
    <message>
        <source>verification</source>
        <translation>проверка</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>no</source>
        <translation>нет</translation>
    </message>
    <message>
        <source>Enter your name as the supervisor first.</source>
        <translation>Сначала введите своё имя (руководитель).</translation>
    </message>
    <message>
        <source>Approved: certificate {0}</source>
        <translation>Утверждена: сертификат {0}</translation>
    </message>
    <message>
        <source>Say why in the comment to reject.</source>
        <translation>Чтобы отклонить, укажите причину в комментарии.</translation>
    </message>
    <message>
        <source>Rejected.</source>
        <translation>Отклонена.</translation>
    </message>
    <message>
        <source>Give the reason of the re-issue in the comment.</source>
        <translation>Укажите причину переиздания в комментарии.</translation>
    </message>
    <message>
        <source>Re-issued: certificate {0} replaces {1}</source>
        <translation>Переиздан: сертификат {0} заменяет {1}</translation>
    </message>
</context>
<context>
    <name>SolvePage</name>
    <message>
        <source>Solve</source>
        <translation>Расчёт</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Назад</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Результаты</translation>
    </message>
    <message>
        <source>Initial solution</source>
        <translation>Начальное решение</translation>
    </message>
    <message>
        <source>Choosing the accelerometer model</source>
        <translation>Выбор модели акселерометров</translation>
    </message>
    <message>
        <source>Choosing the magnetometer model</source>
        <translation>Выбор модели магнитометров</translation>
    </message>
    <message>
        <source>Coupled refinement of both triads</source>
        <translation>Совместное уточнение обоих блоков</translation>
    </message>
    <message>
        <source>Fit report and uncertainty budget</source>
        <translation>Отчёт о подгонке и бюджет неопределённости</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Готово</translation>
    </message>
    <message>
        <source>Solving…</source>
        <translation>Расчёт…</translation>
    </message>
    <message>
        <source>Cancelled. Nothing was changed; you can solve again.</source>
        <translation>Отменено. Ничего не изменено; расчёт можно повторить.</translation>
    </message>
    <message>
        <source>The solve failed: {0}</source>
        <translation>Расчёт не удался: {0}</translation>
    </message>
    <message>
        <source>{0} positions captured ({1} for verification). The solver fits the accelerometers, the magnetometers and the stand&apos;s azimuth offset Δα; it runs in the background and can be cancelled.</source>
        <translation>Записано положений: {0} (из них проверочных: {1}). Расчёт находит параметры акселерометров, магнитометров и смещение нуля азимута стенда Δα; он идёт в фоне и может быть отменён.</translation>
    </message>
</context>
<context>
    <name>Workflow</name>
    <message>
        <source>Enter the probe model.</source>
        <translation>Укажите модель прибора.</translation>
    </message>
    <message>
        <source>Enter the probe serial number.</source>
        <translation>Укажите заводской номер прибора.</translation>
    </message>
    <message>
        <source>Enter the operator&apos;s name.</source>
        <translation>Укажите имя оператора.</translation>
    </message>
    <message>
        <source>Latitude must be between -90° and 90°.</source>
        <translation>Широта должна быть от -90° до 90°.</translation>
    </message>
    <message>
        <source>Longitude must be between -180° and 360°.</source>
        <translation>Долгота должна быть от -180° до 360°.</translation>
    </message>
    <message>
        <source>Dip must be between -90° and 90°.</source>
        <translation>Наклонение должно быть от -90° до 90°.</translation>
    </message>
    <message>
        <source>Total field must be between 1000 and 100000 nT.</source>
        <translation>Полное поле должно быть от 1000 до 100000 нТл.</translation>
    </message>
    <message>
        <source>The stage 1 azimuth limb setting must be in 0…360°.</source>
        <translation>Азимутальный лимб этапа 1 должен быть в пределах 0…360°.</translation>
    </message>
    <message>
        <source>The date must be YYYY-MM-DD.</source>
        <translation>Дата должна быть в виде ГГГГ-ММ-ДД.</translation>
    </message>
    <message>
        <source>Probe link opened.</source>
        <translation>Связь с прибором открыта.</translation>
    </message>
    <message>
        <source>Probe link closed.</source>
        <translation>Связь с прибором закрыта.</translation>
    </message>
    <message>
        <source>Connect a probe or the simulator first.</source>
        <translation>Сначала подключите прибор или имитатор.</translation>
    </message>
    <message>
        <source>Probe link: {0} → {1}</source>
        <translation>Связь с прибором: {0} → {1}</translation>
    </message>
    <message>
        <source>{0} sentence(s) rejected ({1}).</source>
        <translation>Отброшено посылок: {0} ({1}).</translation>
    </message>
    <message>
        <source>{0} frame(s) dropped before #{1}.</source>
        <translation>Потеряно кадров перед №{1}: {0}.</translation>
    </message>
    <message>
        <source>already holds {0} captured positions; open it to resume or choose another file</source>
        <translation>уже содержит записанных положений: {0}; откройте его, чтобы продолжить, или выберите другой файл</translation>
    </message>
    <message>
        <source>New session {0}.</source>
        <translation>Новый сеанс {0}.</translation>
    </message>
    <message>
        <source>{0} frame(s) dropped: the program fell behind the probe.</source>
        <translation>Потеряно кадров: {0} — программа не успевала за прибором.</translation>
    </message>
    <message>
        <source>is a folder; choose a file name</source>
        <translation>это папка; укажите имя файла</translation>
    </message>
    <message>
        <source>exists and is not a session this program can resume ({0}); it is kept as it is — choose another file name</source>
        <translation>файл существует, но это не сеанс, который программа может продолжить ({0}); он оставлен как есть — выберите другое имя файла</translation>
    </message>
    <message>
        <source>Resumed {0}: {1} of {2} positions captured.</source>
        <translation>Продолжен {0}: записано {1} из {2} положений.</translation>
    </message>
    <message>
        <source>Enter the session details first.</source>
        <translation>Сначала заполните данные сеанса.</translation>
    </message>
    <message>
        <source>Positions still missing: {0}.</source>
        <translation>Не записаны положения: {0}.</translation>
    </message>
    <message>
        <source>The quadrant zenith must be between 0° and 180°.</source>
        <translation>Зенит по квадранту должен быть от 0° до 180°.</translation>
    </message>
    <message>
        <source>Simulator: stand moved to {0}.</source>
        <translation>Имитатор: стенд установлен в {0}.</translation>
    </message>
    <message>
        <source>No position to capture.</source>
        <translation>Нет положения для записи.</translation>
    </message>
    <message>
        <source>The probe link is down ({0}); capture waits for it.</source>
        <translation>Нет связи с прибором ({0}); запись ждёт её.</translation>
    </message>
    <message>
        <source>Waiting for the probe to be still.</source>
        <translation>Ожидание неподвижности прибора.</translation>
    </message>
    <message>
        <source>Enter the zenith read on the quadrant.</source>
        <translation>Введите зенит, снятый по квадранту.</translation>
    </message>
    <message>
        <source>Capture refused; override with a reason.</source>
        <translation>Запись отклонена; можно записать с указанием причины.</translation>
    </message>
    <message>
        <source>{0} was NOT captured: the session file could not be written ({1}).</source>
        <translation>{0} НЕ записано: файл сеанса не удалось записать ({1}).</translation>
    </message>
    <message>
        <source>Captured {0} ({1} frames).</source>
        <translation>Записано {0} (кадров: {1}).</translation>
    </message>
    <message>
        <source>The results are stale now: solve again before the export.</source>
        <translation>Результаты устарели: перед экспортом выполните расчёт заново.</translation>
    </message>
    <message>
        <source>Solving…</source>
        <translation>Расчёт…</translation>
    </message>
    <message>
        <source>Solved: calibration accepted.</source>
        <translation>Расчёт выполнен: калибровка принята.</translation>
    </message>
    <message>
        <source>Solved, but the calibration failed its quality gates.</source>
        <translation>Расчёт выполнен, но калибровка не прошла критерии качества.</translation>
    </message>
    <message>
        <source>residual far above the rest (probably misplaced)</source>
        <translation>невязка намного больше остальных (вероятно, неверная установка)</translation>
    </message>
    <message>
        <source>Solve failed: {0}</source>
        <translation>Расчёт не удался: {0}</translation>
    </message>
    <message>
        <source>The session changed after the solve; solve again before the export.</source>
        <translation>Сеанс изменился после расчёта; перед экспортом выполните расчёт заново.</translation>
    </message>
    <message>
        <source>Solve cancelled.</source>
        <translation>Расчёт отменён.</translation>
    </message>
    <message>
        <source>Solve first.</source>
        <translation>Сначала выполните расчёт.</translation>
    </message>
    <message>
        <source>{0} lies {1:.1f}° out of plane {2} of the other positions: redo it.</source>
        <translation>{0} на {1:.1f}° вне плоскости {2}, заданной остальными положениями: повторите его.</translation>
    </message>
    <message>
        <source>The probe on the link reports serial {0}, the session is for serial {1}: positions are checked on the raw data only, never against another probe&apos;s calibration.</source>
        <translation>Подключённый прибор сообщает заводской номер {0}, а сеанс ведётся для номера {1}: положения проверяются только по сырым данным, а не по калибровке другого прибора.</translation>
    </message>
    <message>
        <source>The bench calibration could not be solved: {0}</source>
        <translation>Калибровку для проверок на стенде рассчитать не удалось: {0}</translation>
    </message>
    <message>
        <source>Wait for the solve or export to end (or cancel it) before a new session.</source>
        <translation>Дождитесь окончания расчёта или экспорта (или отмените его), прежде чем начинать новый сеанс.</translation>
    </message>
    <message>
        <source>New session: enter the probe&apos;s details.</source>
        <translation>Новый сеанс: введите данные прибора.</translation>
    </message>
    <message>
        <source>Exported to {0} (exit status {1}).</source>
        <translation>Экспортировано в {0} (код завершения {1}).</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>отменено</translation>
    </message>
    <message>
        <source>Export failed: {0}</source>
        <translation>Ошибка экспорта: {0}</translation>
    </message>
    <message>
        <source>Preliminary calibration from stage 1: the checks use it from now on.</source>
        <translation>Предварительная калибровка по этапу 1: дальше проверки положений идут по ней.</translation>
    </message>
    <message>
        <source>Calibration from all 48 positions: the verification checks use it.</source>
        <translation>Калибровка по всем 48 положениям: по ней проверяются контрольные положения.</translation>
    </message>
    <message>
        <source>Bench check: {0}</source>
        <translation>Проверка на стенде: {0}</translation>
    </message>
</context>
</TS>
