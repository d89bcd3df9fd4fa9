<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU" sourcelanguage="en_US">
<context>
    <name>Checks</name>
    <message>
        <source>the model</source>
        <translation>модель</translation>
    </message>
    <message>
        <source>term %1 (missing)</source>
        <translation>терм %1 (отсутствует)</translation>
    </message>
    <message>
        <source>%1 (deleted)</source>
        <translation>%1 (среди удалённых)</translation>
    </message>
    <message>
        <source>prop %1 (missing)</source>
        <translation>высказывание %1 (отсутствует)</translation>
    </message>
    <message>
        <source>rule %1 (missing)</source>
        <translation>правило %1 (отсутствует)</translation>
    </message>
    <message>
        <source>script %1 (missing)</source>
        <translation>сценарий %1 (отсутствует)</translation>
    </message>
    <message>
        <source>The term has an empty name.</source>
        <translation>У терма пустое имя.</translation>
    </message>
    <message>
        <source>Give it a name.</source>
        <translation>Дайте ему имя.</translation>
    </message>
    <message>
        <source>Another live term has the same name «%1» (ID %2).</source>
        <translation>Имя «%1» уже носит другой терм модели (ID %2).</translation>
    </message>
    <message>
        <source>Rename one of them.</source>
        <translation>Дайте одному из них другое имя.</translation>
    </message>
    <message>
        <source>Rename it «%1».</source>
        <translation>Переименуйте в «%1».</translation>
    </message>
    <message>
        <source>The description has %1 characters; the robot&apos;s database allows 255.</source>
        <translation>Длина описания — %1 симв.; база данных робота допускает не больше 255.</translation>
    </message>
    <message>
        <source>Shorten it to 255 characters.</source>
        <translation>Сократите его до 255 символов.</translation>
    </message>
    <message>
        <source>The term is on a classification cycle: %1.</source>
        <translation>Терм лежит на цикле классификации: %1.</translation>
    </message>
    <message>
        <source>Remove one of the ЭТО props on the cycle.</source>
        <translation>Удалите одно из высказываний ЭТО на этом цикле.</translation>
    </message>
    <message>
        <source>TermTypes disagree with the classification props: ancestors missing: %1; extra: %2.</source>
        <translation>TermTypes расходится с высказываниями классификации: недостающие предки: %1; лишние: %2.</translation>
    </message>
    <message>
        <source>Edit the term&apos;s superclasses in Sema, or export: export --robot recomputes TermTypes.</source>
        <translation>Измените надклассы терма в Sema или выполните экспорт: export --robot пересчитывает TermTypes.</translation>
    </message>
    <message>
        <source>The term has the same volume as %1: it takes part in the same predicates and props in the same places, so the robot cannot tell them apart.</source>
        <translation>У терма тот же объём, что и у %1: он входит в те же предикаты и высказывания на тех же местах, поэтому робот не может их различить.</translation>
    </message>
    <message>
        <source>Add a prop that tells them apart, or merge them.</source>
        <translation>Добавьте высказывание, которое их различает, или объедините их.</translation>
    </message>
    <message>
        <source>The predicate has an empty name.</source>
        <translation>У предиката пустое имя.</translation>
    </message>
    <message>
        <source>Another live predicate has the same name «%1» (ID %2).</source>
        <translation>Имя «%1» уже носит другой предикат модели (ID %2).</translation>
    </message>
    <message>
        <source>The name is not in upper case.</source>
        <translation>Имя записано не заглавными буквами.</translation>
    </message>
    <message>
        <source>TermCount is %1, but the template has %2 slots.</source>
        <translation>TermCount равен %1, а слотов в шаблоне: %2.</translation>
    </message>
    <message>
        <source>Make TermCount the number of slots.</source>
        <translation>Сделайте TermCount равным числу слотов.</translation>
    </message>
    <message>
        <source>The slots are numbered %1; expected 1 to %2.</source>
        <translation>Номера слотов: %1; ожидаются номера от 1 до %2.</translation>
    </message>
    <message>
        <source>Renumber the slots.</source>
        <translation>Перенумеруйте слоты.</translation>
    </message>
    <message>
        <source>Slot %1 names %2, which is not a live term.</source>
        <translation>Слот %1 ссылается на %2, а такого терма в модели нет.</translation>
    </message>
    <message>
        <source>Choose a live type-term.</source>
        <translation>Выберите терм-тип из модели.</translation>
    </message>
    <message>
        <source>Slot %1 holds %2, a constant term (it has no subclasses); predicates relate type-terms.</source>
        <translation>В слоте %1 стоит %2 — терм-константа (у него нет подклассов); предикаты связывают термы-типы.</translation>
    </message>
    <message>
        <source>Use the constant&apos;s type, or add subclasses to %2.</source>
        <translation>Укажите тип этой константы или добавьте подклассы к %2.</translation>
    </message>
    <message>
        <source>TypeID %1 is not a predicate type.</source>
        <translation>TypeID %1 не является типом предиката.</translation>
    </message>
    <message>
        <source>Choose Свойство, Классификация, Состояние, Позиция or Принадлежность.</source>
        <translation>Выберите Свойство, Классификация, Состояние, Позиция или Принадлежность.</translation>
    </message>
    <message>
        <source>The classification predicate has %1 slots; classification relates two terms.</source>
        <translation>У предиката классификации слотов: %1; классификация связывает два терма.</translation>
    </message>
    <message>
        <source>Give it two slots: the subclass and the class.</source>
        <translation>Задайте ему два слота: подкласс и класс.</translation>
    </message>
    <message>
        <source>The prop&apos;s predicate %1 is not a live predicate.</source>
        <translation>Высказывание ссылается на предикат %1, которого нет в модели.</translation>
    </message>
    <message>
        <source>Delete the prop, or restore the predicate.</source>
        <translation>Удалите высказывание или восстановите предикат.</translation>
    </message>
    <message>
        <source>The prop&apos;s rows name different predicates: %1.</source>
        <translation>Строки высказывания ссылаются на разные предикаты: %1.</translation>
    </message>
    <message>
        <source>Make every row of the prop name one predicate.</source>
        <translation>Сделайте так, чтобы все строки высказывания ссылались на один предикат.</translation>
    </message>
    <message>
        <source>The prop has %1 terms, but %2 has %3 slots.</source>
        <translation>Термов в высказывании: %1, а слотов у предиката %2: %3.</translation>
    </message>
    <message>
        <source>Add or remove terms.</source>
        <translation>Добавьте или удалите термы.</translation>
    </message>
    <message>
        <source>The prop&apos;s rows are numbered %1; expected 1 to %2.</source>
        <translation>Номера строк высказывания: %1; ожидаются номера от 1 до %2.</translation>
    </message>
    <message>
        <source>Renumber the rows.</source>
        <translation>Перенумеруйте строки.</translation>
    </message>
    <message>
        <source>Choose a live term.</source>
        <translation>Выберите терм из модели.</translation>
    </message>
    <message>
        <source>Slot %1 holds %2, which is not a %3.</source>
        <translation>В слоте %1 стоит %2, не относящийся к типу %3.</translation>
    </message>
    <message>
        <source>Choose a term of type %3, or classify %2 under %3.</source>
        <translation>Выберите терм типа %3 или сделайте %2 подклассом %3.</translation>
    </message>
    <message>
        <source>The same predicate with the same terms is also stored as prop %1.</source>
        <translation>Тот же предикат с теми же термами хранится ещё и как высказывание %1.</translation>
    </message>
    <message>
        <source>Keep one of them and move its group validities to it.</source>
        <translation>Оставьте одно из них и перенесите на него достоверности второго в группах.</translation>
    </message>
    <message>
        <source>The prop is in no group, so it is false in every context.</source>
        <translation>Высказывание не входит ни в одну группу, поэтому ложно в любом контексте.</translation>
    </message>
    <message>
        <source>Add it to a group with a validity, or delete it.</source>
        <translation>Добавьте его в группу с достоверностью или удалите.</translation>
    </message>
    <message>
        <source>%1 has validity %2; a validity is 0 to 100.</source>
        <translation>Достоверность %1 равна %2; допустимы значения от 0 до 100.</translation>
    </message>
    <message>
        <source>Set a validity from 0 to 100.</source>
        <translation>Задайте достоверность от 0 до 100.</translation>
    </message>
    <message>
        <source>%1 is in the group %2 times.</source>
        <translation>%1 входит в группу несколько раз: %2.</translation>
    </message>
    <message>
        <source>Keep one of its rows.</source>
        <translation>Оставьте только одну его строку.</translation>
    </message>
    <message>
        <source>A membership names prop %1, which does not exist.</source>
        <translation>Строка группы ссылается на высказывание %1, которого не существует.</translation>
    </message>
    <message>
        <source>Remove the membership.</source>
        <translation>Удалите эту строку из группы.</translation>
    </message>
    <message>
        <source>%1 and %2 are both facts here: two different states of %3.</source>
        <translation>%1 и %2 оба здесь — факты: это два разных состояния %3.</translation>
    </message>
    <message>
        <source>Lower the validity of one of them, or move it to another group.</source>
        <translation>Понизьте достоверность одного из них или перенесите его в другую группу.</translation>
    </message>
    <message>
        <source>The rule has an empty name.</source>
        <translation>У правила пустое имя.</translation>
    </message>
    <message>
        <source>Another live rule has the same name «%1» (ID %2).</source>
        <translation>Имя «%1» уже носит другое правило модели (ID %2).</translation>
    </message>
    <message>
        <source>TypeID %1 is not a rule type.</source>
        <translation>TypeID %1 не является типом правила.</translation>
    </message>
    <message>
        <source>Choose Логика, Действие or Событие.</source>
        <translation>Выберите Логика, Действие или Событие.</translation>
    </message>
    <message>
        <source>ParamCount is %1, but the rule has %2 parameters.</source>
        <translation>ParamCount равен %1, а параметров у правила: %2.</translation>
    </message>
    <message>
        <source>Make ParamCount the number of parameters.</source>
        <translation>Сделайте ParamCount равным числу параметров.</translation>
    </message>
    <message>
        <source>The parameters are numbered %1; expected 1 to %2.</source>
        <translation>Номера параметров: %1; ожидаются номера от 1 до %2.</translation>
    </message>
    <message>
        <source>Renumber the parameters.</source>
        <translation>Перенумеруйте параметры.</translation>
    </message>
    <message>
        <source>Parameter %1 is named «%2»; a variable&apos;s name starts with ?.</source>
        <translation>Параметр %1 назван «%2»; имя переменной начинается с ?.</translation>
    </message>
    <message>
        <source>Rename it «?%2».</source>
        <translation>Переименуйте в «?%2».</translation>
    </message>
    <message>
        <source>Parameters %2 are all named %1.</source>
        <translation>Параметры %2 названы одинаково: %1.</translation>
    </message>
    <message>
        <source>Rename all but one of them.</source>
        <translation>Переименуйте все, кроме одного.</translation>
    </message>
    <message>
        <source>The rule names %1, which is not a live term.</source>
        <translation>Правило ссылается на %1, а такого терма в модели нет.</translation>
    </message>
    <message>
        <source>The statement&apos;s predicate %1 is not a live predicate.</source>
        <translation>Утверждение ссылается на предикат %1, которого нет в модели.</translation>
    </message>
    <message>
        <source>Choose a live predicate.</source>
        <translation>Выберите предикат из модели.</translation>
    </message>
    <message>
        <source>The statement gives %1 %2 terms in slots %3; the predicate has %4 slots.</source>
        <translation>Утверждение задаёт предикату %1 термов: %2 (в слотах %3), а слотов у предиката: %4.</translation>
    </message>
    <message>
        <source>Give one term per slot.</source>
        <translation>Задайте по одному терму на слот.</translation>
    </message>
    <message>
        <source>The precondition uses %1, which is not a parameter.</source>
        <translation>Предусловие использует %1, но это не параметр.</translation>
    </message>
    <message>
        <source>Declare %1 in the parameters.</source>
        <translation>Объявите %1 в параметрах.</translation>
    </message>
    <message>
        <source>The effect uses %1, which is not a parameter, so the effect cannot be grounded.</source>
        <translation>Эффект использует %1, но это не параметр, поэтому эффект нельзя означить.</translation>
    </message>
    <message>
        <source>Declare %1 in the parameters, or use a constant.</source>
        <translation>Объявите %1 в параметрах или используйте константу.</translation>
    </message>
    <message>
        <source>The statement types %1 as %2, but the parameter is a %3.</source>
        <translation>Утверждение задаёт для %1 тип %2, а тип параметра — %3.</translation>
    </message>
    <message>
        <source>The constant %1 in slot %2 of %3 is not a %4.</source>
        <translation>Константа %1 в слоте %2 предиката %3 не относится к типу %4.</translation>
    </message>
    <message>
        <source>Choose a term of type %4.</source>
        <translation>Выберите терм типа %4.</translation>
    </message>
    <message>
        <source>%1 is a %2, but slot %3 of %4 takes a %5, and the two types have no term in common: no binding can fit.</source>
        <translation>%1 имеет тип %2, а слот %3 предиката %4 принимает %5, и у этих типов нет общих термов: ни одно означивание не подойдёт.</translation>
    </message>
    <message>
        <source>Change the type of %1, or the statement.</source>
        <translation>Измените тип %1 или само утверждение.</translation>
    </message>
    <message>
        <source>%1 is a %2, but slot %3 of %4 takes a %5: only some bindings of %1 fit.</source>
        <translation>%1 имеет тип %2, а слот %3 предиката %4 принимает %5: подойдут лишь некоторые означивания %1.</translation>
    </message>
    <message>
        <source>Narrow the type of %1 to %5.</source>
        <translation>Сузьте тип %1 до %5.</translation>
    </message>
    <message>
        <source>Parameter %1 is used in no statement.</source>
        <translation>Параметр %1 не используется ни в одном утверждении.</translation>
    </message>
    <message>
        <source>Use it, or remove it.</source>
        <translation>Используйте его или удалите.</translation>
    </message>
    <message>
        <source>The threshold is %1; a threshold is 0 to 100.</source>
        <translation>Порог равен %1; допустимы значения от 0 до 100.</translation>
    </message>
    <message>
        <source>Set it from 0 to 100.</source>
        <translation>Задайте значение от 0 до 100.</translation>
    </message>
    <message>
        <source>The probability is %1; a probability is 0 to 100.</source>
        <translation>Вероятность равна %1; допустимы значения от 0 до 100.</translation>
    </message>
    <message>
        <source>The event has no probability, so the simulator never fires it.</source>
        <translation>У события нет вероятности, поэтому в симуляторе оно никогда не сработает.</translation>
    </message>
    <message>
        <source>Give it a probability.</source>
        <translation>Задайте ему вероятность.</translation>
    </message>
    <message>
        <source>The rule has probability %1, but only events use one.</source>
        <translation>У правила задана вероятность %1, но вероятность используют только события.</translation>
    </message>
    <message>
        <source>Remove the probability, or make the rule an event.</source>
        <translation>Удалите вероятность или сделайте правило событием.</translation>
    </message>
    <message>
        <source>Precondition %1 (%2) can never hold: no group has a fitting prop with validity %3 or more, and no rule&apos;s Effect+ makes one.</source>
        <translation>Предусловие %1 (%2) никогда не выполнится: ни в одной группе нет подходящего высказывания с достоверностью %3 или выше, и ни одно правило не создаёт его своим Эффектом+.</translation>
    </message>
    <message>
        <source>Add the missing facts to a group, or fix the precondition.</source>
        <translation>Добавьте недостающие факты в группу или исправьте предусловие.</translation>
    </message>
    <message>
        <source>The script has an empty name.</source>
        <translation>У сценария пустое имя.</translation>
    </message>
    <message>
        <source>Another live script has the same name «%1» (ID %2).</source>
        <translation>Имя «%1» уже носит другой сценарий модели (ID %2).</translation>
    </message>
    <message>
        <source>StepCount is %1, but the script has %2 steps.</source>
        <translation>StepCount равен %1, а шагов в сценарии: %2.</translation>
    </message>
    <message>
        <source>Make StepCount the number of steps.</source>
        <translation>Сделайте StepCount равным числу шагов.</translation>
    </message>
    <message>
        <source>The step numbers %1 do not fit the steps 1 to %2.</source>
        <translation>Номера шагов %1 не укладываются в диапазон от 1 до %2.</translation>
    </message>
    <message>
        <source>Renumber the steps.</source>
        <translation>Перенумеруйте шаги.</translation>
    </message>
    <message>
        <source>Step %1 names %2, which is not a live rule or script.</source>
        <translation>Шаг %1 ссылается на %2, а такого правила или сценария в модели нет.</translation>
    </message>
    <message>
        <source>Choose a live Action rule or script.</source>
        <translation>Выберите из модели правило типа Действие или сценарий.</translation>
    </message>
    <message>
        <source>Step %1 names %2, which is not an Action rule; only actions are plan steps.</source>
        <translation>Шаг %1 ссылается на %2, но это не правило типа Действие; шагами плана бывают только действия.</translation>
    </message>
    <message>
        <source>Choose an Action rule.</source>
        <translation>Выберите правило типа Действие.</translation>
    </message>
    <message>
        <source>Step %1 gives %2 %3 terms, but it has %4 parameters.</source>
        <translation>Шаг %1 задаёт правилу %2 термов: %3, а параметров у него: %4.</translation>
    </message>
    <message>
        <source>Give one term per parameter.</source>
        <translation>Задайте по одному терму на параметр.</translation>
    </message>
    <message>
        <source>Step %1 binds parameter %2 to %3, which does not fit %4.</source>
        <translation>Шаг %1 означивает параметр %2 термом %3, который не подходит к типу %4.</translation>
    </message>
    <message>
        <source>Step %1 names %2, which is not a live term.</source>
        <translation>Шаг %1 ссылается на %2, а такого терма в модели нет.</translation>
    </message>
    <message>
        <source>The script calls itself through sub-scripts: %1.</source>
        <translation>Сценарий вызывает сам себя через подсценарии: %1.</translation>
    </message>
    <message>
        <source>Remove one of the sub-script steps on the cycle.</source>
        <translation>Удалите один из шагов-подсценариев на этом цикле.</translation>
    </message>
    <message>
        <source>The facts of step %1 name prop %2, which is not a live prop.</source>
        <translation>Факты шага %1 ссылаются на высказывание %2, которого нет в модели.</translation>
    </message>
    <message>
        <source>Remove the fact, or restore the prop.</source>
        <translation>Удалите факт или восстановите высказывание.</translation>
    </message>
    <message>
        <source>The script has no steps, but its precondition marks %1 as a control fact.</source>
        <translation>В сценарии нет шагов, но его предусловие отмечает %1 как контрольный факт.</translation>
    </message>
    <message>
        <source>Clear the control mark, or add steps.</source>
        <translation>Снимите отметку контрольного факта или добавьте шаги.</translation>
    </message>
    <message>
        <source>The context names group %1, which is not a live group.</source>
        <translation>Контекст ссылается на группу %1, которой нет в модели.</translation>
    </message>
    <message>
        <source>Remove it from the context.</source>
        <translation>Уберите её из контекста.</translation>
    </message>
    <message>
        <source>Goal %1 names prop %2, which is not a live prop.</source>
        <translation>Цель %1 ссылается на высказывание %2, которого нет в модели.</translation>
    </message>
    <message>
        <source>Remove the goal.</source>
        <translation>Удалите цель.</translation>
    </message>
    <message>
        <source>Goal %1 uses the predicate %2, which is not a live predicate.</source>
        <translation>Цель %1 использует предикат %2, которого нет в модели.</translation>
    </message>
    <message>
        <source>Goal %1 names %2, which is not a live term.</source>
        <translation>Цель %1 ссылается на %2, а такого терма в модели нет.</translation>
    </message>
    <message>
        <source>Goal %1 (%2) has %3 terms, but its predicate has %4 slots.</source>
        <translation>Термов в цели %1 (%2): %3, а слотов у её предиката: %4.</translation>
    </message>
    <message>
        <source>There is no live term Терм, the root of the classification.</source>
        <translation>В модели нет терма Терм — корня классификации.</translation>
    </message>
    <message>
        <source>Create the term Терм, or restore it.</source>
        <translation>Создайте терм Терм или восстановите его.</translation>
    </message>
    <message>
        <source>Table %1 has more than one row with the key %2; only the last one is checked.</source>
        <translation>В таблице %1 несколько строк с ключом %2; проверяется только последняя.</translation>
    </message>
    <message>
        <source>Delete one of the rows.</source>
        <translation>Удалите одну из строк.</translation>
    </message>
    <message>
        <source>Fix: %1</source>
        <translation>Исправление: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n ошибка</numerusform>
            <numerusform>%n ошибки</numerusform>
            <numerusform>%n ошибок</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n предупреждение</numerusform>
            <numerusform>%n предупреждения</numerusform>
            <numerusform>%n предупреждений</numerusform>
        </translation>
    </message>
    <message>
        <source>The term has no superclass, so neither it nor the terms below it are under %1: no slot or parameter accepts them.</source>
        <translation>У терма нет надкласса, поэтому ни он, ни термы под ним не лежат под %1: их не примет ни один слот и ни один параметр.</translation>
    </message>
    <message>
        <source>Add a superclass: «%2» это %1, or это a type below %1.</source>
        <translation>Добавьте надкласс: «%2» это %1 или это тип под %1.</translation>
    </message>
    <message>
        <source>Make them agree: declare %1 as %2 in the parameters, or write %3 %1 in the statement.</source>
        <translation>Согласуйте их: объявите %1 как %2 в параметрах или напишите в утверждении %3 %1.</translation>
    </message>
    <message>
        <source>Choose a term of type %4, or classify %3 under %4.</source>
        <translation>Выберите терм типа %4 или сделайте %3 подклассом %4.</translation>
    </message>
    <message>
        <source>Step %1 binds parameter %2 to %3, but the rule fixes that parameter to %4.</source>
        <translation>Шаг %1 связывает параметр %2 с %3, но правило закрепляет этот параметр за %4.</translation>
    </message>
    <message>
        <source>Write %4 there.</source>
        <translation>Укажите там %4.</translation>
    </message>
    <message>
        <source>slot %1</source>
        <translation>слот %1</translation>
    </message>
    <message>
        <source>prop %1</source>
        <translation>высказывание %1</translation>
    </message>
    <message>
        <source>parameter %1</source>
        <translation>параметр %1</translation>
    </message>
    <message>
        <source>precondition %1</source>
        <translation>предусловие %1</translation>
    </message>
    <message>
        <source>effect+ %1</source>
        <translation>эффект+ %1</translation>
    </message>
    <message>
        <source>effect- %1</source>
        <translation>эффект- %1</translation>
    </message>
    <message>
        <source>step %1</source>
        <translation>шаг %1</translation>
    </message>
    <message>
        <source>precondition, prop %1</source>
        <translation>предусловие, высказывание %1</translation>
    </message>
    <message>
        <source>step %1, prop %2</source>
        <translation>шаг %1, высказывание %2</translation>
    </message>
    <message>
        <source>context %1</source>
        <translation>контекст %1</translation>
    </message>
    <message>
        <source>goal %1</source>
        <translation>цель %1</translation>
    </message>
    <message>
        <source>key</source>
        <translation>ключ</translation>
    </message>
    <message>
        <source>the robot itself</source>
        <translation>сам робот</translation>
    </message>
    <message>
        <source>The name has white space or control characters; names are words joined by hyphens.</source>
        <translation>В имени есть пробелы или управляющие символы; имя — это слова, соединённые дефисами.</translation>
    </message>
    <message>
        <source>ID %1 (missing)</source>
        <translation>ID %1 (отсутствует)</translation>
    </message>
    <message>
        <source>the check was cancelled</source>
        <translation>проверка отменена</translation>
    </message>
    <message numerus="yes">
        <source>and %n more</source>
        <translation>
            <numerusform>и ещё %n</numerusform>
            <numerusform>и ещё %n</numerusform>
            <numerusform>и ещё %n</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ElementText</name>
    <message>
        <source>ID %1</source>
        <translation>ID %1</translation>
    </message>
    <message>
        <source>Type-term</source>
        <translation>Терм-Тип</translation>
    </message>
    <message>
        <source>Constant-term</source>
        <translation>Терм-Константа</translation>
    </message>
    <message numerus="yes">
        <source>%n subclass(es)</source>
        <translation>
            <numerusform>%n подкласс</numerusform>
            <numerusform>%n подкласса</numerusform>
            <numerusform>%n подклассов</numerusform>
        </translation>
    </message>
    <message>
        <source>Predicate</source>
        <translation>Предикат</translation>
    </message>
    <message numerus="yes">
        <source>%n slot(s)</source>
        <translation>
            <numerusform>%n слот</numerusform>
            <numerusform>%n слота</numerusform>
            <numerusform>%n слотов</numerusform>
        </translation>
    </message>
    <message>
        <source>Group of props</source>
        <translation>Группа высказываний</translation>
    </message>
    <message numerus="yes">
        <source>%n prop(s)</source>
        <translation>
            <numerusform>%n высказывание</numerusform>
            <numerusform>%n высказывания</numerusform>
            <numerusform>%n высказываний</numerusform>
        </translation>
    </message>
    <message>
        <source>Logic rule</source>
        <translation>Правило логики</translation>
    </message>
    <message>
        <source>Event rule</source>
        <translation>Событие</translation>
    </message>
    <message>
        <source>Action rule</source>
        <translation>Действие</translation>
    </message>
    <message>
        <source>Reflex (an action with no effects)</source>
        <translation>Рефлекс (действие без эффектов)</translation>
    </message>
    <message>
        <source>threshold %1</source>
        <translation>порог %1</translation>
    </message>
    <message>
        <source>probability %1</source>
        <translation>вероятность %1</translation>
    </message>
    <message>
        <source>Script (stored plan)</source>
        <translation>Сценарий (сохранённый план)</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation>
            <numerusform>%n шаг</numerusform>
            <numerusform>%n шага</numerusform>
            <numerusform>%n шагов</numerusform>
        </translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>expects a plan</source>
        <translation>ожидается план</translation>
    </message>
    <message>
        <source>expects no plan</source>
        <translation>ожидается, что плана нет</translation>
    </message>
</context>
<context>
    <name>Loader</name>
    <message>
        <source>term</source>
        <translation>терм</translation>
    </message>
    <message>
        <source>term &apos;%1&apos; is already defined differently: here &quot;%2&quot;, %3 &quot;%4&quot;</source>
        <translation>терм «%1» уже определён иначе: здесь «%2», %3 — «%4»</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Терм</translation>
    </message>
    <message>
        <source>unknown predicate type &apos;%1&apos; (expected Свойство, Классификация, Состояние, Позиция or Принадлежность)</source>
        <translation>неизвестный тип предиката «%1» (ожидается Свойство, Классификация, Состояние, Позиция или Принадлежность)</translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; is defined differently at %2</source>
        <translation>предикат «%1» определён иначе в другом месте (%2)</translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; is already defined differently (%2)</source>
        <translation>предикат «%1» уже определён иначе (%2)</translation>
    </message>
    <message>
        <source>predicate</source>
        <translation>предикат</translation>
    </message>
    <message>
        <source>Predicate</source>
        <translation>Предикат</translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; has no slots (expected at least one type-term)</source>
        <translation>у предиката «%1» нет слотов (нужен хотя бы один терм-тип)</translation>
    </message>
    <message>
        <source>classification predicate &apos;%1&apos; has %2 slots (expected 2)</source>
        <translation>у предиката классификации «%1» слотов: %2 (ожидается 2)</translation>
    </message>
    <message>
        <source>group</source>
        <translation>группа</translation>
    </message>
    <message>
        <source>group &apos;%1&apos; is already described differently: here &quot;%2&quot;, %3 &quot;%4&quot;</source>
        <translation>группа «%1» уже описана иначе: здесь «%2», %3 — «%4»</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>Группа</translation>
    </message>
    <message>
        <source>&apos;это&apos; needs a classification predicate such as ЭТО in the model</source>
        <translation>для &apos;это&apos; в модели нужен предикат классификации, например ЭТО</translation>
    </message>
    <message>
        <source>%1 takes %2 terms, found %3</source>
        <translation>слотов у %1: %2, а термов найдено: %3</translation>
    </message>
    <message>
        <source>internal: classification prop %1 was not created first</source>
        <translation>внутренняя ошибка: высказывание классификации %1 не было создано заранее</translation>
    </message>
    <message>
        <source>&apos;%1&apos; does not fit slot %2 of %3 (expected %4 or a term below it)</source>
        <translation>«%1» не подходит к слоту %2 предиката %3 (ожидается %4 или терм ниже него)</translation>
    </message>
    <message>
        <source>this prop is already in group &apos;%1&apos; at %2 with validity %3</source>
        <translation>это высказывание уже входит в группу «%1» (%2) с достоверностью %3</translation>
    </message>
    <message>
        <source>this prop has validity %1 in group &apos;%2&apos; of %3; here %4</source>
        <translation>в группе «%2» модели %3 у этого высказывания достоверность %1, а здесь — %4</translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation>Импортировать %1</translation>
    </message>
    <message>
        <source>%1: not valid UTF-8 text (the notation is UTF-8)</source>
        <translation>%1: текст не в кодировке UTF-8 (нотация записывается в UTF-8)</translation>
    </message>
    <message>
        <source>parameter %1 is declared twice in rule &apos;%2&apos;</source>
        <translation>параметр %1 объявлен в правиле «%2» дважды</translation>
    </message>
    <message>
        <source>variable %1 is not a parameter of rule &apos;%2&apos; and has no type here (expected Type %1)</source>
        <translation>переменная %1 не является параметром правила «%2», и здесь у неё не указан тип (ожидается Тип %1)</translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; is defined differently at %2</source>
        <translation>правило «%1» определено иначе в другом месте (%2)</translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; is already defined differently (%2)</source>
        <translation>правило «%1» уже определено иначе (%2)</translation>
    </message>
    <message>
        <source>rule</source>
        <translation>правило</translation>
    </message>
    <message>
        <source>Script</source>
        <translation>Сценарий</translation>
    </message>
    <message>
        <source>step %1 found where step %2 was expected (steps are numbered 1, 2, …)</source>
        <translation>найден шаг %1, а ожидался шаг %2 (шаги нумеруются 1, 2, …)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an Action rule (a plan step is an action or a sub-plan)</source>
        <translation>«%1» — не правило типа Действие (шаг плана — это действие или подплан)</translation>
    </message>
    <message numerus="yes">
        <source>%1 takes %n term(s) (its parameters), found %2</source>
        <translation>
            <numerusform>%1 принимает %n терм (по числу параметров), а найдено: %2</numerusform>
            <numerusform>%1 принимает %n терма (по числу параметров), а найдено: %2</numerusform>
            <numerusform>%1 принимает %n термов (по числу параметров), а найдено: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>plan &apos;%1&apos; is defined differently at %2</source>
        <translation>план «%1» определён иначе в другом месте (%2)</translation>
    </message>
    <message>
        <source>plan &apos;%1&apos; is already defined differently (%2)</source>
        <translation>план «%1» уже определён иначе (%2)</translation>
    </message>
    <message>
        <source>script</source>
        <translation>сценарий</translation>
    </message>
    <message>
        <source>task &apos;%1&apos; is defined differently at %2</source>
        <translation>задача «%1» определена иначе в другом месте (%2)</translation>
    </message>
    <message>
        <source>task &apos;%1&apos; is already defined differently (%2)</source>
        <translation>задача «%1» уже определена иначе (%2)</translation>
    </message>
    <message>
        <source>task</source>
        <translation>задача</translation>
    </message>
    <message>
        <source>line %1</source>
        <translation>строка %1</translation>
    </message>
    <message>
        <source>%1 in %2 (%3)</source>
        <translation>%1 в %2 (ID %3)</translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; is described differently at %3</source>
        <translation>%1 «%2»: описание расходится с данным в другом месте (%3)</translation>
    </message>
    <message>
        <source>in the model</source>
        <translation>в модели</translation>
    </message>
    <message>
        <source>in the model or in this file</source>
        <translation>в модели или в этом файле</translation>
    </message>
    <message>
        <source>unknown term &apos;%1&apos; (expected a term defined %2)</source>
        <translation>неизвестный терм «%1» (ожидается терм, определённый %2)</translation>
    </message>
    <message>
        <source>unknown predicate &apos;%1&apos; (expected a predicate defined %2)</source>
        <translation>неизвестный предикат «%1» (ожидается предикат, определённый %2)</translation>
    </message>
    <message>
        <source>unknown group &apos;%1&apos; (expected a group defined %2)</source>
        <translation>неизвестная группа «%1» (ожидается группа, определённая %2)</translation>
    </message>
    <message>
        <source>unknown plan &apos;%1&apos; (expected a plan defined %2)</source>
        <translation>неизвестный план «%1» (ожидается план, определённый %2)</translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos; (expected an Action rule defined %2)</source>
        <translation>неизвестное действие «%1» (ожидается правило типа Действие, определённое %2)</translation>
    </message>
</context>
<context>
    <name>Model</name>
    <message>
        <source>the description of %1 &apos;%2&apos; has %3 characters (at most %4)</source>
        <translation>%1 «%2»: длина описания — %3 симв. (допустимо не больше %4)</translation>
    </message>
    <message>
        <source>%1 of &apos;%2&apos; is %3 (expected 0..100)</source>
        <translation>«%2»: %1 — %3 (ожидается 0..100)</translation>
    </message>
    <message>
        <source>no %1 with ID %2</source>
        <translation>%1 с ID %2 отсутствует</translation>
    </message>
    <message>
        <source>no deleted %1 with ID %2</source>
        <translation>%1 с ID %2 отсутствует среди удалённых</translation>
    </message>
    <message>
        <source>Delete %1 %2</source>
        <translation>Удалить: %1 %2</translation>
    </message>
    <message>
        <source>Restore %1 %2</source>
        <translation>Восстановить: %1 %2</translation>
    </message>
    <message>
        <source>a %1 named &apos;%2&apos; already exists (ID %3); rename it first</source>
        <translation>%1 с именем «%2» уже есть (ID %3); сначала переименуйте этот элемент</translation>
    </message>
    <message>
        <source>Predicate</source>
        <translation>Предикат</translation>
    </message>
    <message>
        <source>predicate</source>
        <translation>предикат</translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; has unknown type %2 (expected one of the PredicateTypes)</source>
        <translation>у предиката «%1» неизвестный тип %2 (ожидается один из PredicateTypes)</translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; has no slots (expected at least one term)</source>
        <translation>у предиката «%1» нет слотов (нужен хотя бы один терм)</translation>
    </message>
    <message>
        <source>slot %1 of predicate &apos;%2&apos; names no term (ID %3)</source>
        <translation>слот %1 предиката «%2» ссылается на несуществующий терм (ID %3)</translation>
    </message>
    <message>
        <source>classification predicate &apos;%1&apos; has %2 slots (expected 2: subclass, superclass)</source>
        <translation>у предиката классификации «%1» слотов: %2 (ожидается 2: подкласс, надкласс)</translation>
    </message>
    <message>
        <source>a predicate named &apos;%1&apos; already exists (ID %2)</source>
        <translation>предикат с именем «%1» уже есть (ID %2)</translation>
    </message>
    <message>
        <source>Create predicate %1</source>
        <translation>Создать предикат %1</translation>
    </message>
    <message>
        <source>no predicate with ID %1</source>
        <translation>нет предиката с ID %1</translation>
    </message>
    <message>
        <source>Change predicate %1</source>
        <translation>Изменить предикат %1</translation>
    </message>
    <message numerus="yes">
        <source>predicate &apos;%1&apos; has %n props; its classification type cannot change while it has props</source>
        <translation>
            <numerusform>у предиката «%1» %n высказывание; пока у него есть высказывания, тип Классификация нельзя ни задать, ни снять</numerusform>
            <numerusform>у предиката «%1» %n высказывания; пока у него есть высказывания, тип Классификация нельзя ни задать, ни снять</numerusform>
            <numerusform>у предиката «%1» %n высказываний; пока у него есть высказывания, тип Классификация нельзя ни задать, ни снять</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 has %2 terms; the predicate would have %3 slots</source>
        <translation>термов в %1: %2, а слотов у предиката стало бы: %3</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; would not fit slot %3 (%4)</source>
        <translation>%1: «%2» не подойдёт к слоту %3 (%4)</translation>
    </message>
    <message>
        <source>predicate %1 is used by rule %2; remove that use first</source>
        <translation>предикат %1 используется в правиле %2; сначала уберите это использование</translation>
    </message>
    <message>
        <source>predicate %1 still has props; delete them first</source>
        <translation>у предиката %1 ещё есть высказывания; сначала удалите их</translation>
    </message>
    <message>
        <source>%1 takes %2 terms, not %3</source>
        <translation>слотов у %1: %2, а термов задано: %3</translation>
    </message>
    <message>
        <source>slot %1 of %2 names no term (ID %3)</source>
        <translation>слот %1 предиката %2 ссылается на несуществующий терм (ID %3)</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; does not fit slot %3 (expected %4 or a term below it)</source>
        <translation>%1: «%2» не подходит к слоту %3 (ожидается %4 или терм ниже него)</translation>
    </message>
    <message>
        <source>%1 already exists (prop %2)</source>
        <translation>%1 уже есть (высказывание %2)</translation>
    </message>
    <message>
        <source>Create %1</source>
        <translation>Создать %1</translation>
    </message>
    <message>
        <source>no prop with ID %1</source>
        <translation>нет высказывания с ID %1</translation>
    </message>
    <message>
        <source>Change %1 to %2</source>
        <translation>Заменить %1 на %2</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>Удалить %1</translation>
    </message>
    <message>
        <source>%1 is used by %2; remove that use first</source>
        <translation>%1 используется: %2; сначала уберите это использование</translation>
    </message>
    <message>
        <source>no deleted prop with ID %1</source>
        <translation>нет удалённого высказывания с ID %1</translation>
    </message>
    <message>
        <source>Restore %1</source>
        <translation>Восстановить %1</translation>
    </message>
    <message>
        <source>Create group %1</source>
        <translation>Создать группу %1</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>Группа</translation>
    </message>
    <message>
        <source>group</source>
        <translation>группа</translation>
    </message>
    <message>
        <source>a group named &apos;%1&apos; already exists (ID %2)</source>
        <translation>группа с именем «%1» уже есть (ID %2)</translation>
    </message>
    <message>
        <source>no group with ID %1</source>
        <translation>нет группы с ID %1</translation>
    </message>
    <message>
        <source>Change group %1</source>
        <translation>Изменить группу %1</translation>
    </message>
    <message>
        <source>group %1 is the context of task %2; remove that use first</source>
        <translation>группа %1 входит в контекст задачи %2; сначала уберите её оттуда</translation>
    </message>
    <message>
        <source>validity %1 is out of range (expected 0..100)</source>
        <translation>достоверность %1 вне диапазона (ожидается 0..100)</translation>
    </message>
    <message>
        <source>Set validity of %1 in %2 to %3</source>
        <translation>Задать достоверность %1 в группе %2: %3</translation>
    </message>
    <message>
        <source>Remove %1 from %2</source>
        <translation>Убрать %1 из группы %2</translation>
    </message>
    <message>
        <source>%1 is not in group %2</source>
        <translation>%1 не входит в группу %2</translation>
    </message>
    <message>
        <source>Rule</source>
        <translation>Правило</translation>
    </message>
    <message>
        <source>rule</source>
        <translation>правило</translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; has unknown type %2 (expected Логика, Действие or Событие)</source>
        <translation>у правила «%1» неизвестный тип %2 (ожидается Логика, Действие или Событие)</translation>
    </message>
    <message>
        <source>the threshold</source>
        <translation>порог</translation>
    </message>
    <message>
        <source>the probability</source>
        <translation>вероятность</translation>
    </message>
    <message>
        <source>parameter %1 of rule &apos;%2&apos; names no term (ID %3)</source>
        <translation>параметр %1 правила «%2» ссылается на несуществующий терм (ID %3)</translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; declares parameter %2 twice</source>
        <translation>правило «%1» объявляет параметр %2 дважды</translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; names no predicate (ID %2)</source>
        <translation>правило «%1» ссылается на несуществующий предикат (ID %2)</translation>
    </message>
    <message>
        <source>rule &apos;%1&apos;: %2 takes %3 terms, not %4</source>
        <translation>правило «%1»: слотов у %2: %3, а термов задано: %4</translation>
    </message>
    <message>
        <source>rule &apos;%1&apos;: %2 names no term (ID %3)</source>
        <translation>правило «%1»: %2 ссылается на несуществующий терм (ID %3)</translation>
    </message>
    <message>
        <source>rule &apos;%1&apos;: a variable of %2 has no name</source>
        <translation>правило «%1»: у переменной в %2 нет имени</translation>
    </message>
    <message>
        <source>a rule named &apos;%1&apos; already exists (ID %2)</source>
        <translation>правило с именем «%1» уже есть (ID %2)</translation>
    </message>
    <message>
        <source>Create rule %1</source>
        <translation>Создать правило %1</translation>
    </message>
    <message>
        <source>no rule with ID %1</source>
        <translation>нет правила с ID %1</translation>
    </message>
    <message>
        <source>Change rule %1</source>
        <translation>Изменить правило %1</translation>
    </message>
    <message>
        <source>rule %1 is a step of script %2; remove that step first</source>
        <translation>правило %1 — шаг сценария %2; сначала удалите этот шаг</translation>
    </message>
    <message>
        <source>Script</source>
        <translation>Сценарий</translation>
    </message>
    <message>
        <source>script</source>
        <translation>сценарий</translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: no prop with ID %3</source>
        <translation>сценарий «%1», шаг %2: нет высказывания с ID %3</translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: %3 is listed twice</source>
        <translation>сценарий «%1», шаг %2: высказывание %3 указано дважды</translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: no script with ID %3</source>
        <translation>сценарий «%1», шаг %2: нет сценария с ID %3</translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: no rule with ID %3</source>
        <translation>сценарий «%1», шаг %2: нет правила с ID %3</translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: no term with ID %3</source>
        <translation>сценарий «%1», шаг %2: нет терма с ID %3</translation>
    </message>
    <message>
        <source>a script named &apos;%1&apos; already exists (ID %2)</source>
        <translation>сценарий с именем «%1» уже есть (ID %2)</translation>
    </message>
    <message>
        <source>Create script %1</source>
        <translation>Создать сценарий %1</translation>
    </message>
    <message>
        <source>no script with ID %1</source>
        <translation>нет сценария с ID %1</translation>
    </message>
    <message>
        <source>Change script %1</source>
        <translation>Изменить сценарий %1</translation>
    </message>
    <message>
        <source>script %1 is a step of script %2; remove that step first</source>
        <translation>сценарий %1 — шаг сценария %2; сначала удалите этот шаг</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>task</source>
        <translation>задача</translation>
    </message>
    <message>
        <source>task &apos;%1&apos;: no group with ID %2</source>
        <translation>задача «%1»: нет группы с ID %2</translation>
    </message>
    <message>
        <source>task &apos;%1&apos;: no prop with ID %2</source>
        <translation>задача «%1»: нет высказывания с ID %2</translation>
    </message>
    <message>
        <source>the minimum validity</source>
        <translation>минимальная достоверность</translation>
    </message>
    <message>
        <source>the minimum success rate</source>
        <translation>минимальная доля успехов</translation>
    </message>
    <message>
        <source>task &apos;%1&apos;: at most %2 steps (expected 0 or more)</source>
        <translation>задача «%1»: предел числа шагов %2 (ожидается 0 или больше)</translation>
    </message>
    <message>
        <source>task &apos;%1&apos;: %2 runs (expected 1 or more)</source>
        <translation>задача «%1»: число прогонов %2 (ожидается 1 или больше)</translation>
    </message>
    <message>
        <source>a task named &apos;%1&apos; already exists (ID %2)</source>
        <translation>задача с именем «%1» уже есть (ID %2)</translation>
    </message>
    <message>
        <source>Create task %1</source>
        <translation>Создать задачу %1</translation>
    </message>
    <message>
        <source>no task with ID %1</source>
        <translation>нет задачи с ID %1</translation>
    </message>
    <message>
        <source>Change task %1</source>
        <translation>Изменить задачу %1</translation>
    </message>
    <message>
        <source>%1: the model is open read-only</source>
        <translation>%1: модель открыта только для чтения</translation>
    </message>
    <message>
        <source>%1: a database in the paper&apos;s schema from another tool; save it as a Sema model before editing</source>
        <translation>%1: база данных в схеме статьи, созданная другой программой; перед редактированием сохраните её как модель Sema</translation>
    </message>
    <message>
        <source>%1: cannot read table %2</source>
        <translation>%1: не удаётся прочитать таблицу %2</translation>
    </message>
    <message>
        <source>%1 name is empty (expected a name such as Шкаф-Платяной)</source>
        <translation>%1: пустое имя (нужно имя вида Шкаф-Платяной)</translation>
    </message>
    <message>
        <source>%1 name &apos;%2&apos; contains a line break</source>
        <translation>%1: имя «%2» содержит перевод строки</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Терм</translation>
    </message>
    <message>
        <source>a term named &apos;%1&apos; already exists (ID %2)</source>
        <translation>терм с именем «%1» уже есть (ID %2)</translation>
    </message>
    <message>
        <source>Create term %1</source>
        <translation>Создать терм %1</translation>
    </message>
    <message>
        <source>no term with ID %1</source>
        <translation>нет терма с ID %1</translation>
    </message>
    <message>
        <source>Rename term %1 to %2</source>
        <translation>Переименовать терм %1 в %2</translation>
    </message>
    <message>
        <source>Describe term %1</source>
        <translation>Изменить описание терма %1</translation>
    </message>
    <message>
        <source>predicate %1 (slot %2)</source>
        <translation>предикат %1 (слот %2)</translation>
    </message>
    <message>
        <source>rule %1</source>
        <translation>правило %1</translation>
    </message>
    <message>
        <source>script %1</source>
        <translation>сценарий %1</translation>
    </message>
    <message>
        <source>script %1 (step %2)</source>
        <translation>сценарий %1 (шаг %2)</translation>
    </message>
    <message>
        <source>task %1</source>
        <translation>задача %1</translation>
    </message>
    <message numerus="yes">
        <source> and %n more</source>
        <translation>
            <numerusform> и ещё %n</numerusform>
            <numerusform> и ещё %n</numerusform>
            <numerusform> и ещё %n</numerusform>
        </translation>
    </message>
    <message>
        <source>&apos;%1&apos; is the root of the classification and cannot be deleted</source>
        <translation>«%1» — корень классификации, его нельзя удалить</translation>
    </message>
    <message>
        <source>Delete term %1</source>
        <translation>Удалить терм %1</translation>
    </message>
    <message>
        <source>term &apos;%1&apos; is used by %2; remove those uses first</source>
        <translation>терм «%1» используется: %2; сначала уберите эти использования</translation>
    </message>
    <message>
        <source>term &apos;%1&apos; appears in %2, used by %3; remove those uses first</source>
        <translation>терм «%1» входит в %2, а это высказывание используется: %3; сначала уберите эти использования</translation>
    </message>
    <message>
        <source>no deleted term with ID %1</source>
        <translation>нет удалённого терма с ID %1</translation>
    </message>
    <message>
        <source>Restore term %1</source>
        <translation>Восстановить терм %1</translation>
    </message>
    <message>
        <source>a term named &apos;%1&apos; already exists (ID %2); rename it first</source>
        <translation>терм с именем «%1» уже есть (ID %2); сначала переименуйте его</translation>
    </message>
    <message>
        <source>the model has no classification predicate (such as ЭТО)</source>
        <translation>в модели нет предиката классификации (такого как ЭТО)</translation>
    </message>
    <message>
        <source>Add superclass %1 → %2</source>
        <translation>Добавить надкласс: %1 → %2</translation>
    </message>
    <message>
        <source>no such terms: %1, %2</source>
        <translation>нет таких термов: %1, %2</translation>
    </message>
    <message>
        <source>Remove superclass %1 → %2</source>
        <translation>Убрать надкласс: %1 → %2</translation>
    </message>
    <message>
        <source>%1 is used by %2; remove those uses first</source>
        <translation>%1 используется: %2; сначала уберите эти использования</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a direct superclass of &apos;%2&apos;</source>
        <translation>«%1» не является прямым надклассом «%2»</translation>
    </message>
    <message>
        <source>&apos;%1&apos; это &apos;%2&apos; would make a classification cycle: %3</source>
        <translation>«%1» это «%2» создаст цикл классификации: %3</translation>
    </message>
    <message>
        <source>classification cycle: %1</source>
        <translation>цикл классификации: %1</translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: %3 is not an Action rule</source>
        <translation>сценарий «%1», шаг %2: %3 — не правило типа Действие</translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: %3 takes %4 terms, not %5</source>
        <translation>сценарий «%1», шаг %2: параметров у %3: %4, а термов задано: %5</translation>
    </message>
    <message>
        <source>term</source>
        <translation>терм</translation>
    </message>
    <message>
        <source>Change term %1</source>
        <translation>Изменить терм %1</translation>
    </message>
    <message>
        <source>You (%1) may only read the model “%2” on %3: your role has no privilege to write it (ask the server&apos;s administrator for %4)</source>
        <translation>Вы (%1) можете только читать модель «%2» на %3: у вашей роли нет права её изменять (попросите администратора сервера о роли %4)</translation>
    </message>
    <message>
        <source>change #%1 “%2” cannot be reverted: a bulk load is recorded without its rows</source>
        <translation>изменение №%1 «%2» нельзя откатить: массовая загрузка записана без своих строк</translation>
    </message>
    <message>
        <source>Revert “%1”</source>
        <translation>Откатить «%1»</translation>
    </message>
    <message>
        <source>prop %1</source>
        <translation>высказывание %1</translation>
    </message>
    <message>
        <source>cannot revert change #%1 “%2”: %3; nothing was changed</source>
        <translation>нельзя откатить изменение №%1 «%2»: %3; ничего не изменено</translation>
    </message>
    <message>
        <source>%1 %2 would be named “%3”, which %1 %4 is named now</source>
        <translation>%1 %2 получил бы имя «%3», которое теперь носит %1 %4</translation>
    </message>
    <message>
        <source>%1 %2 names %3 %4, which has been deleted since</source>
        <translation>%1 %2 ссылается на %3 %4, удалённый с тех пор</translation>
    </message>
    <message>
        <source>prop %1: %2</source>
        <translation>высказывание %1: %2</translation>
    </message>
    <message>
        <source>%1 would be there twice (prop %2 is now)</source>
        <translation>%1 оказалось бы в модели дважды (теперь это высказывание %2)</translation>
    </message>
    <message>
        <source>it would delete %1 %2, which %3 still use</source>
        <translation>оно удалило бы %1 %2, которым ещё пользуются: %3</translation>
    </message>
    <message>
        <source>another client changed the element</source>
        <translation>другой клиент изменил элемент</translation>
    </message>
    <message>
        <source>%1 changed the element at %2 (“%3”)</source>
        <translation>%1 изменил(а) элемент в %2 («%3»)</translation>
    </message>
    <message>
        <source>%1: %2 since you began editing its text, so “%3” was not made; nothing was changed. Apply again to replace it with your text, or Revert to see it</source>
        <translation>%1: %2 после того, как вы начали править его текст, поэтому «%3» не выполнено; ничего не изменено. Примените ещё раз, чтобы заменить его вашим текстом, или нажмите «Сбросить», чтобы увидеть его</translation>
    </message>
</context>
<context>
    <name>Notation</name>
    <message>
        <source>a quoted string</source>
        <translation>строка в кавычках</translation>
    </message>
    <message>
        <source>the end of the file</source>
        <translation>конец файла</translation>
    </message>
    <message>
        <source>found %1, expected %2</source>
        <translation>найдено: %1, ожидалось: %2</translation>
    </message>
    <message>
        <source>the section opened at line %1 is not closed; &apos;)&apos; assumed before %2</source>
        <translation>раздел, открытый в строке %1, не закрыт; &apos;)&apos; подразумевается перед тем, что здесь найдено: %2</translation>
    </message>
    <message>
        <source>&apos;)&apos; closing the section opened at line %1</source>
        <translation>&apos;)&apos;, закрывающая раздел, открытый в строке %1</translation>
    </message>
    <message>
        <source>a fact such as _НАХОДИТСЯ-В_(Стол, Кабинет)</source>
        <translation>факт вида _НАХОДИТСЯ-В_(Стол, Кабинет)</translation>
    </message>
    <message>
        <source>the superclass after &apos;это&apos;</source>
        <translation>надкласс после &apos;это&apos;</translation>
    </message>
    <message>
        <source>&apos;(&apos; after the predicate name %1</source>
        <translation>&apos;(&apos; после имени предиката %1</translation>
    </message>
    <message>
        <source>a term</source>
        <translation>терм</translation>
    </message>
    <message>
        <source>&apos;,&apos; or &apos;)&apos; in the terms of %1</source>
        <translation>&apos;,&apos; или &apos;)&apos; в списке термов %1</translation>
    </message>
    <message>
        <source>a validity 0..100 after &apos;:&apos;</source>
        <translation>достоверность 0..100 после &apos;:&apos;</translation>
    </message>
    <message>
        <source>a validity 0..100</source>
        <translation>достоверность 0..100</translation>
    </message>
    <message>
        <source>a term name</source>
        <translation>имя терма</translation>
    </message>
    <message>
        <source>&apos;%1&apos; starts a second term on the line of &apos;%2&apos;; a name with spaces is written in quotes (&quot;%2 %1&quot;)</source>
        <translation>«%1» начинает второй терм в строке терма «%2»; имя с пробелами записывается в кавычках (&quot;%2 %1&quot;)</translation>
    </message>
    <message>
        <source>a superclass after &apos;это&apos;</source>
        <translation>надкласс после &apos;это&apos;</translation>
    </message>
    <message>
        <source>a predicate type (Свойство, Классификация, Состояние, Позиция, Принадлежность)</source>
        <translation>тип предиката (Свойство, Классификация, Состояние, Позиция, Принадлежность)</translation>
    </message>
    <message>
        <source>a predicate name after its type</source>
        <translation>имя предиката после его типа</translation>
    </message>
    <message>
        <source>&apos;(&apos; and the slots of %1</source>
        <translation>&apos;(&apos; и слоты предиката %1</translation>
    </message>
    <message>
        <source>a slot type-term</source>
        <translation>терм-тип слота</translation>
    </message>
    <message>
        <source>&apos;,&apos; or &apos;)&apos; in the slots of %1</source>
        <translation>&apos;,&apos; или &apos;)&apos; в списке слотов %1</translation>
    </message>
    <message>
        <source>a group name</source>
        <translation>имя группы</translation>
    </message>
    <message>
        <source>a prop without validity (props in no group have none)</source>
        <translation>высказывание без достоверности (у высказываний вне групп её нет)</translation>
    </message>
    <message>
        <source>&apos;(&apos; and a section</source>
        <translation>&apos;(&apos; и раздел</translation>
    </message>
    <message>
        <source>&apos;:&apos; after the section name</source>
        <translation>&apos;:&apos; после имени раздела</translation>
    </message>
    <message>
        <source>the rule&apos;s name</source>
        <translation>имя правила</translation>
    </message>
    <message>
        <source>the parameter&apos;s type before %1</source>
        <translation>тип параметра перед %1</translation>
    </message>
    <message>
        <source>a parameter: Type ?name, or a constant term</source>
        <translation>параметр: Тип ?имя или терм-константа</translation>
    </message>
    <message>
        <source>a statement such as _НАХОДИТСЯ-В_(Объект ?r, Помещение ?x)</source>
        <translation>утверждение вида _НАХОДИТСЯ-В_(Объект ?r, Помещение ?x)</translation>
    </message>
    <message>
        <source>&apos;(&apos; after %1</source>
        <translation>&apos;(&apos; после %1</translation>
    </message>
    <message>
        <source>a term, or Type ?variable</source>
        <translation>терм или Тип ?переменная</translation>
    </message>
    <message>
        <source>&apos;,&apos; or &apos;)&apos; in %1</source>
        <translation>&apos;,&apos; или &apos;)&apos; в %1</translation>
    </message>
    <message>
        <source>a number 0..100</source>
        <translation>число 0..100</translation>
    </message>
    <message>
        <source>a quoted description</source>
        <translation>описание в кавычках</translation>
    </message>
    <message>
        <source>a rule section (Параметры, Предусловие, Эффект+, Эффект-, Порог, Вероятность, Описание)</source>
        <translation>раздел правила (Параметры, Предусловие, Эффект+, Эффект-, Порог, Вероятность, Описание)</translation>
    </message>
    <message>
        <source>the plan&apos;s name</source>
        <translation>имя плана</translation>
    </message>
    <message>
        <source>the sub-plan&apos;s name</source>
        <translation>имя подплана</translation>
    </message>
    <message>
        <source>an action such as Движение-РБ-в_от_до_(…), or План: Name</source>
        <translation>действие вида Движение-РБ-в_от_до_(…) или План: Имя</translation>
    </message>
    <message>
        <source>&apos;(&apos; and the terms of action %1</source>
        <translation>&apos;(&apos; и термы действия %1</translation>
    </message>
    <message>
        <source>a plan section (Предусловие, a step number, Описание)</source>
        <translation>раздел плана (Предусловие, номер шага, Описание)</translation>
    </message>
    <message>
        <source>the task&apos;s name</source>
        <translation>имя задачи</translation>
    </message>
    <message>
        <source>план or нет-плана</source>
        <translation>план или нет-плана</translation>
    </message>
    <message>
        <source>a number of steps</source>
        <translation>число шагов</translation>
    </message>
    <message>
        <source>a success rate in percent</source>
        <translation>доля успехов в процентах</translation>
    </message>
    <message>
        <source>a number of runs</source>
        <translation>число прогонов</translation>
    </message>
    <message>
        <source>a task section (Контекст, Цель, Ожидание, Макс-шагов, Мин-достоверность, Мин-успех, Прогонов, Описание)</source>
        <translation>раздел задачи (Контекст, Цель, Ожидание, Макс-шагов, Мин-достоверность, Мин-успех, Прогонов, Описание)</translation>
    </message>
    <message>
        <source>a section header (Термы:, Предикаты:, Группа:, Высказывания:, Логика:, Действие:, Событие:, План:, Задача:)</source>
        <translation>заголовок раздела (Термы:, Предикаты:, Группа:, Высказывания:, Логика:, Действие:, Событие:, План:, Задача:)</translation>
    </message>
    <message>
        <source>a section header such as Термы: or Действие:</source>
        <translation>заголовок раздела, например Термы: или Действие:</translation>
    </message>
    <message>
        <source>the next section header or the end of the file</source>
        <translation>заголовок следующего раздела или конец файла</translation>
    </message>
    <message>
        <source>the end of the fact</source>
        <translation>конец факта</translation>
    </message>
    <message>
        <source>a term definition</source>
        <translation>определение терма</translation>
    </message>
    <message>
        <source>a predicate definition</source>
        <translation>определение предиката</translation>
    </message>
    <message>
        <source>a group</source>
        <translation>группа</translation>
    </message>
    <message>
        <source>props in no group</source>
        <translation>высказывания вне групп</translation>
    </message>
    <message>
        <source>a rule</source>
        <translation>правило</translation>
    </message>
    <message>
        <source>a script</source>
        <translation>сценарий</translation>
    </message>
    <message>
        <source>a task</source>
        <translation>задача</translation>
    </message>
    <message>
        <source>term</source>
        <translation>терм</translation>
    </message>
    <message>
        <source>predicate</source>
        <translation>предикат</translation>
    </message>
    <message>
        <source>group</source>
        <translation>группа</translation>
    </message>
    <message>
        <source>rule</source>
        <translation>правило</translation>
    </message>
    <message>
        <source>script</source>
        <translation>сценарий</translation>
    </message>
    <message>
        <source>task</source>
        <translation>задача</translation>
    </message>
    <message numerus="yes">
        <source>%n terms</source>
        <translation>
            <numerusform>%n терм</numerusform>
            <numerusform>%n терма</numerusform>
            <numerusform>%n термов</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n predicates</source>
        <translation>
            <numerusform>%n предикат</numerusform>
            <numerusform>%n предиката</numerusform>
            <numerusform>%n предикатов</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n groups</source>
        <translation>
            <numerusform>%n группа</numerusform>
            <numerusform>%n группы</numerusform>
            <numerusform>%n групп</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n rules</source>
        <translation>
            <numerusform>%n правило</numerusform>
            <numerusform>%n правила</numerusform>
            <numerusform>%n правил</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n scripts</source>
        <translation>
            <numerusform>%n сценарий</numerusform>
            <numerusform>%n сценария</numerusform>
            <numerusform>%n сценариев</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n tasks</source>
        <translation>
            <numerusform>%n задача</numerusform>
            <numerusform>%n задачи</numerusform>
            <numerusform>%n задач</numerusform>
        </translation>
    </message>
    <message>
        <source>expected exactly one %1 here, found none</source>
        <translation>здесь должен быть ровно один элемент (%1), а не найдено ни одного</translation>
    </message>
    <message>
        <source>expected exactly one %1 here, found %2</source>
        <translation>здесь должен быть ровно один элемент (%1), а найдено: %2</translation>
    </message>
</context>
<context>
    <name>PlanGraph</name>
    <message>
        <source>Context</source>
        <translation>Контекст</translation>
    </message>
    <message>
        <source>validity %1</source>
        <translation>достоверность %1</translation>
    </message>
    <message>
        <source>Goal</source>
        <translation>Цель</translation>
    </message>
    <message>
        <source>probability %1%</source>
        <translation>вероятность %1%</translation>
    </message>
    <message>
        <source>the goal</source>
        <translation>цель</translation>
    </message>
    <message>
        <source>goal reached</source>
        <translation>цель достигнута</translation>
    </message>
    <message numerus="yes">
        <source>… %n more</source>
        <translation>
            <numerusform>… ещё %n</numerusform>
            <numerusform>… ещё %n</numerusform>
            <numerusform>… ещё %n</numerusform>
        </translation>
    </message>
    <message>
        <source>Facts, level %1: %2 of %3 shown</source>
        <translation>Факты, уровень %1: показано %2 из %3</translation>
    </message>
    <message>
        <source>the goals first appear</source>
        <translation>впервые появляются цели</translation>
    </message>
    <message>
        <source>the graph levels off</source>
        <translation>граф стабилизируется</translation>
    </message>
    <message>
        <source>Actions, level %1: %2 of %3 shown</source>
        <translation>Действия, уровень %1: показано %2 из %3</translation>
    </message>
</context>
<context>
    <name>PlanPanel</name>
    <message>
        <source>The model could not be read: %1</source>
        <translation>Не удалось прочитать модель: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s) in %1 parallel step(s), validity %2</source>
        <translation>
            <numerusform>%n шаг, параллельных шагов: %1, достоверность %2</numerusform>
            <numerusform>%n шага, параллельных шагов: %1, достоверность %2</numerusform>
            <numerusform>%n шагов, параллельных шагов: %1, достоверность %2</numerusform>
        </translation>
    </message>
    <message>
        <source> · %1 ms</source>
        <translation> · %1 мс</translation>
    </message>
    <message>
        <source>Planning was cancelled.</source>
        <translation>Планирование отменено.</translation>
    </message>
    <message>
        <source>No plan within the level limit.</source>
        <translation>В пределах допустимого числа уровней план не найден.</translation>
    </message>
    <message>
        <source>No plan: %1 can never hold in this context.</source>
        <translation>Плана нет: %1 в этом контексте никогда не станет истинным.</translation>
    </message>
    <message>
        <source>No plan: each goal can be reached, but never all together (the graph levels off at level %1).</source>
        <translation>Плана нет: каждая цель достижима, но все вместе — никогда (граф стабилизируется на уровне %1).</translation>
    </message>
    <message>
        <source>No plan: %1</source>
        <translation>Плана нет: %1</translation>
    </message>
</context>
<context>
    <name>Planner</name>
    <message>
        <source>Rule «%1»: %2 is not one of its parameters; the planner leaves the rule out (see sema-cli check)</source>
        <translation>Правило «%1»: %2 — не его параметр; Планировщик не использует это правило (см. sema-cli check)</translation>
    </message>
    <message>
        <source>A derived fact has more than %1 derivations; the planner uses the first %1 of them, and may miss a plan that needs another</source>
        <translation>У выводимого Факта больше %1 выводов; Планировщик использует первые %1 из них и может не найти план, которому нужен другой</translation>
    </message>
    <message>
        <source>grounding stopped: more than %1 bindings, the last from rule %2 (a rule whose parameters its preconditions do not tie to facts ranges over every term of their types)</source>
        <translation>конкретизация остановлена: больше %1 привязок, последняя — из Правила %2 (Правило, чьи Параметры Предусловия не связывают с Фактами, перебирает все Термы их типов)</translation>
    </message>
</context>
<context>
    <name>Simulation</name>
    <message>
        <source>false</source>
        <translation>ложно</translation>
    </message>
    <message>
        <source>the Script %1</source>
        <translation>Сценарий %1</translation>
    </message>
    <message>
        <source>the planner&apos;s plan</source>
        <translation>план Планировщика</translation>
    </message>
    <message>
        <source>before</source>
        <translation>до шага</translation>
    </message>
    <message>
        <source>during</source>
        <translation>во время шага</translation>
    </message>
    <message>
        <source>after</source>
        <translation>после шага</translation>
    </message>
    <message>
        <source>start</source>
        <translation>начало</translation>
    </message>
    <message>
        <source>plan %1</source>
        <translation>план %1</translation>
    </message>
    <message>
        <source>plan %1, step %2, %3</source>
        <translation>план %1, шаг %2, %3</translation>
    </message>
    <message>
        <source>nothing changes</source>
        <translation>ничего не меняется</translation>
    </message>
    <message>
        <source>assumption %1 : %2 is %3 in this world</source>
        <translation>предположение %1 : %2 в этом мире %3</translation>
    </message>
    <message>
        <source>true</source>
        <translation>истинно</translation>
    </message>
    <message>
        <source>the Monitor hands over %1: %2 step(s), validity %3</source>
        <translation>Монитор передаёт %1: шагов %2, достоверность %3</translation>
    </message>
    <message>
        <source>no plan: %1 can never hold from what the Monitor believes</source>
        <translation>плана нет: %1 не может стать истинным из того, что считает Монитор</translation>
    </message>
    <message>
        <source>no plan from what the Monitor believes</source>
        <translation>плана нет из того, что считает Монитор</translation>
    </message>
    <message>
        <source>check %1%2: true</source>
        <translation>проверка %1%2: истинно</translation>
    </message>
    <message>
        <source>check %1%2: FALSE</source>
        <translation>проверка %1%2: ЛОЖНО</translation>
    </message>
    <message>
        <source>injected fault: %1 becomes false (%2)</source>
        <translation>внесённый сбой: %1 становится ложным (%2)</translation>
    </message>
    <message>
        <source>sensor reading: %1</source>
        <translation>показание датчика: %1</translation>
    </message>
    <message>
        <source>reflex %1 fires: the robot stops, then goes on</source>
        <translation>срабатывает рефлекс %1: робот останавливается, затем продолжает</translation>
    </message>
    <message>
        <source>event %1: %2</source>
        <translation>событие %1: %2</translation>
    </message>
    <message>
        <source>done %1: %2</source>
        <translation>выполнено %1: %2</translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: %1 is false before the step; the agent stops</source>
        <translation>НЕПРЕДУСМОТРЕННАЯ СИТУАЦИЯ: %1 ложно перед шагом; Агент останавливается</translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: control fact %1 became false during the step; the agent stops</source>
        <translation>НЕПРЕДУСМОТРЕННАЯ СИТУАЦИЯ: Контрольный Факт %1 стал ложным во время шага; Агент останавливается</translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: the action cannot be finished, its precondition %1 became false during the step (the plan does not watch it: it is not a control fact)</source>
        <translation>НЕПРЕДУСМОТРЕННАЯ СИТУАЦИЯ: действие не завершить, его предусловие %1 стало ложным во время шага (план его не контролирует: это не Контрольный Факт)</translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: the action cannot be done, its precondition %1 is false (the plan does not list it)</source>
        <translation>НЕПРЕДУСМОТРЕННАЯ СИТУАЦИЯ: действие невыполнимо, его предусловие %1 ложно (в плане его нет)</translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: after the last step the goal %1 is false</source>
        <translation>НЕПРЕДУСМОТРЕННАЯ СИТУАЦИЯ: после последнего шага цель %1 ложна</translation>
    </message>
    <message>
        <source>the Monitor believes %1</source>
        <translation>Монитор считает: %1</translation>
    </message>
    <message>
        <source>nothing new</source>
        <translation>ничего нового</translation>
    </message>
    <message>
        <source> (event %1 explains it)</source>
        <translation> (это объясняет событие %1)</translation>
    </message>
    <message>
        <source>replan %1 from what the Monitor believes</source>
        <translation>перепланирование %1 из того, что считает Монитор</translation>
    </message>
    <message>
        <source>the Monitor has replanned %1 time(s), its limit: the goal is not reached</source>
        <translation>Монитор перепланировал %1 раз(а), это предел: цель не достигнута</translation>
    </message>
    <message>
        <source>the goal holds: %1 step(s) done, %2 replan(s)</source>
        <translation>цель достигнута: выполнено шагов %1, перепланирований %2</translation>
    </message>
    <message>
        <source>Goal reached: %1 step(s), %2 replan(s).</source>
        <translation>Цель достигнута: шагов %1, перепланирований %2.</translation>
    </message>
    <message>
        <source>No plan: the goal cannot be reached in this context.</source>
        <translation>Плана нет: в этом контексте цель недостижима.</translation>
    </message>
    <message>
        <source>Goal not reached: after %1 step(s) and %2 replan(s) no plan leads to it.</source>
        <translation>Цель не достигнута: после шагов %1 и перепланирований %2 к ней не ведёт ни один план.</translation>
    </message>
    <message>
        <source>Goal not reached: the replan limit was hit after %1 step(s).</source>
        <translation>Цель не достигнута: предел перепланирований исчерпан после шагов: %1.</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Отменено.</translation>
    </message>
    <message>
        <source>Seed %1; context %2; goal %3
</source>
        <translation>Зерно %1; контекст %2; цель %3
</translation>
    </message>
    <message>
        <source>all %1 assumption(s) of the context are true in this world</source>
        <translation>все предположения контекста (%1) в этом мире истинны</translation>
    </message>
    <message>
        <source>%1 of %2 assumption(s) are true in this world; false: %3</source>
        <translation>в этом мире истинны %1 из %2 предположений; ложны: %3</translation>
    </message>
    <message>
        <source>%1 run(s), seeds %2–%3: %4 reached the goal (%5%)
</source>
        <translation>прогонов %1, зёрна %2–%3: цель достигнута в %4 (%5%)
</translation>
    </message>
    <message>
        <source>mean steps %1, mean replans %2; no plan in %3, replan limit in %4; %5 ms
</source>
        <translation>в среднем шагов %1, перепланирований %2; плана нет в %3, предел перепланирований в %4; %5 мс
</translation>
    </message>
    <message>
        <source>Cancelled before all runs were done.
</source>
        <translation>Отменено до завершения всех прогонов.
</translation>
    </message>
    <message>
        <source>No fact was ever found false.
</source>
        <translation>Ни один факт ни разу не оказался ложным.
</translation>
    </message>
    <message>
        <source>Facts found false, most often first (failures, runs, of them not reached, validity in the context):
</source>
        <translation>Факты, оказавшиеся ложными, сначала самые частые (отказы, прогоны, из них цель не достигнута, достоверность в контексте):
</translation>
    </message>
    <message>
        <source>Event «%1» has no probability: the simulation never fires it</source>
        <translation>У события «%1» нет вероятности: при имитации оно не происходит</translation>
    </message>
    <message>
        <source>The sensor reading %1 at step %2, %3, was never made: the run did not get there.</source>
        <translation>Показание датчика %1 на шаге %2 (%3) так и не поступило: прогон туда не дошёл.</translation>
    </message>
    <message>
        <source>The fault %1 at step %2, %3, was never injected: the run did not get there.</source>
        <translation>Сбой %1 на шаге %2 (%3) так и не был внесён: прогон туда не дошёл.</translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: %1 is false at the end of the plan</source>
        <translation>НЕПРЕДУСМОТРЕННАЯ СИТУАЦИЯ: в конце плана %1 ложно</translation>
    </message>
    <message>
        <source>checks true: %1</source>
        <translation>истинны при проверке: %1</translation>
    </message>
</context>
<context>
    <name>SimulationView</name>
    <message>
        <source>The model could not be opened: %1</source>
        <translation>Не удалось открыть модель: %1</translation>
    </message>
    <message>
        <source>Goal %1 in the context %2</source>
        <translation>Цель %1 в контексте %2</translation>
    </message>
</context>
<context>
    <name>Tasks</name>
    <message>
        <source>its goal names prop %1, which the model no longer has</source>
        <translation>её цель называет высказывание %1, которого в модели больше нет</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>отменено</translation>
    </message>
    <message>
        <source>expected no plan, but there is one of %1 step(s), validity %2</source>
        <translation>ожидалось, что плана нет, но есть план из %1 шаг(ов), достоверность %2</translation>
    </message>
    <message>
        <source>expected a plan, but there is none: the goals are never reached together</source>
        <translation>ожидался план, но его нет: цели никогда не достигаются вместе</translation>
    </message>
    <message>
        <source>expected a plan, but there is none: %1 can never hold</source>
        <translation>ожидался план, но его нет: %1 никогда не станет истинным</translation>
    </message>
    <message>
        <source>expected at most %1 step(s), the plan has %2</source>
        <translation>ожидалось не больше %1 шаг(ов), в плане %2</translation>
    </message>
    <message>
        <source>expected validity at least %1, the plan has %2</source>
        <translation>ожидалась достоверность не ниже %1, у плана %2</translation>
    </message>
    <message>
        <source>expected success in at least %1% of %2 runs, got %3%</source>
        <translation>ожидался успех не менее чем в %1% из %2 прогонов, получено %3%</translation>
    </message>
    <message>
        <source>expected success in at least %1% of %2 runs, got %3%; most often false: %4</source>
        <translation>ожидался успех не менее чем в %1% из %2 прогонов, получено %3%; чаще всего ложно: %4</translation>
    </message>
    <message>
        <source>no plan, as expected</source>
        <translation>плана нет, как и ожидалось</translation>
    </message>
    <message>
        <source>plan of %1 step(s), validity %2</source>
        <translation>план из %1 шаг(ов), достоверность %2</translation>
    </message>
    <message>
        <source>no plan</source>
        <translation>плана нет</translation>
    </message>
    <message>
        <source>, success %1% of %2 runs</source>
        <translation>, успех %1% из %2 прогонов</translation>
    </message>
    <message>
        <source>%1 passed, %2 failed</source>
        <translation>пройдено %1, не пройдено %2</translation>
    </message>
    <message>
        <source>expected a plan, but %1</source>
        <translation>ожидался план, но %1</translation>
    </message>
</context>
<context>
    <name>Validator</name>
    <message>
        <source>step %1</source>
        <translation>шаг %1</translation>
    </message>
    <message>
        <source>%1: no plan &apos;%2&apos; among the model&apos;s scripts</source>
        <translation>%1: среди Сценариев модели нет плана «%2»</translation>
    </message>
    <message>
        <source>%1: no Action rule &apos;%2&apos; in the model</source>
        <translation>%1: в модели нет Правила типа Действие «%2»</translation>
    </message>
    <message>
        <source>%1: unknown term &apos;%2&apos;</source>
        <translation>%1: неизвестный Терм «%2»</translation>
    </message>
    <message>
        <source>%1: the sub-plans nest too deep (a plan that contains itself?)</source>
        <translation>%1: подпланы вложены слишком глубоко (план содержит сам себя?)</translation>
    </message>
    <message>
        <source>%1 (plan %2, precondition)</source>
        <translation>%1 (план %2, предусловие)</translation>
    </message>
    <message>
        <source>%1 (plan %2, step %3)</source>
        <translation>%1 (план %2, шаг %3)</translation>
    </message>
    <message>
        <source>%1: expected exactly one plan (План: …), found %2 plan(s) and %3 other element(s)</source>
        <translation>%1: ожидался ровно один план (План: …), найдено планов: %2, других элементов: %3</translation>
    </message>
    <message>
        <source>the text</source>
        <translation>текст</translation>
    </message>
    <message>
        <source>%1: the plan checks %2 here, but it is false at this point</source>
        <translation>%1: план проверяет здесь %2, но в этот момент это ложно</translation>
    </message>
    <message>
        <source>precondition</source>
        <translation>предусловие</translation>
    </message>
    <message>
        <source>%1: %2 takes %3 term(s), the plan gives %4</source>
        <translation>%1: у %2 параметров %3, в плане Термов %4</translation>
    </message>
    <message>
        <source>%1: parameter %2 of %3 is the constant %4, the plan gives %5</source>
        <translation>%1: параметр %2 правила %3 — константа %4, в плане %5</translation>
    </message>
    <message>
        <source>%1: %2 does not fit parameter %3 of %4 (expected a term below %5)</source>
        <translation>%1: %2 не подходит к параметру %3 правила %4 (ожидался Терм ниже %5)</translation>
    </message>
    <message>
        <source>%1: rule %2 cannot be read (see sema-cli check)</source>
        <translation>%1: правило %2 не читается (см. sema-cli check)</translation>
    </message>
    <message>
        <source>%1: precondition %2 of %3 does not hold: %4 made it false</source>
        <translation>%1: предусловие %2 правила %3 не выполнено: его сделал ложным %4</translation>
    </message>
    <message>
        <source>%1: precondition %2 of %3 does not hold: no group of the context holds it, and no earlier step adds it</source>
        <translation>%1: предусловие %2 правила %3 не выполнено: его нет ни в одной группе контекста, и ни один предыдущий шаг его не добавляет</translation>
    </message>
    <message>
        <source>%1: precondition %2 of %3 has validity %4, below the rule&apos;s threshold %5</source>
        <translation>%1: у предусловия %2 правила %3 достоверность %4, ниже порога правила %5</translation>
    </message>
</context>
<context>
    <name>WhyNot</name>
    <message numerus="yes">
        <source>%1 takes %n parameter(s)</source>
        <translation>
            <numerusform>%1 принимает %n параметр</numerusform>
            <numerusform>%1 принимает %n параметра</numerusform>
            <numerusform>%1 принимает %n параметров</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n term(s) given</source>
        <translation>
            <numerusform>, задан %n терм</numerusform>
            <numerusform>, задано %n терма</numerusform>
            <numerusform>, задано %n термов</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 cannot be read (see sema-cli check)</source>
        <translation>%1 не читается (см. sema-cli check)</translation>
    </message>
    <message>
        <source>holds: %1, validity %2 (threshold %3)</source>
        <translation>выполнено: %1, достоверность %2 (порог %3)</translation>
    </message>
    <message>
        <source>missing: %1 never holds</source>
        <translation>отсутствует: %1 никогда не бывает истинным</translation>
    </message>
    <message>
        <source>missing: %1 does not hold (no validity in this state)</source>
        <translation>отсутствует: %1 ложно (в этом состоянии у него нет достоверности)</translation>
    </message>
    <message>
        <source>below the threshold: %1 reaches at most validity %2 &lt; threshold %3</source>
        <translation>ниже порога: у %1 достоверность не более %2 &lt; порог %3</translation>
    </message>
    <message>
        <source>below the threshold: %1 has validity %2 &lt; threshold %3</source>
        <translation>ниже порога: у %1 достоверность %2 &lt; порог %3</translation>
    </message>
    <message>
        <source>type mismatch: parameter %1 of %2 is the constant %3, not %4</source>
        <translation>несоответствие типов: параметр %1 правила %2 — константа %3, а не %4</translation>
    </message>
    <message>
        <source>type mismatch: %1 does not fit parameter %2 of %3 (expected a term below %4)</source>
        <translation>несоответствие типов: %1 не подходит к параметру %2 правила %3 (ожидается терм ниже %4)</translation>
    </message>
    <message>
        <source>%1 (threshold %2): applies in %3 of %4 binding(s)</source>
        <translation>%1 (порог %2): применяется при %3 из %4 означиваний</translation>
    </message>
    <message>
        <source>Only the first %1 bindings were judged one by one; the number that apply is exact.</source>
        <translation>По отдельности оценены только первые %1 означиваний; число применимых указано точно.</translation>
    </message>
    <message>
        <source>The %1 most promising (fewest failing preconditions first):</source>
        <translation>Самые перспективные (%1; сначала те, где меньше невыполненных предусловий):</translation>
    </message>
    <message>
        <source>%1: applies, its Effect+ facts get validity %2</source>
        <translation>%1: применяется, факты его Эффекта+ получают достоверность %2</translation>
    </message>
    <message numerus="yes">
        <source>%1: does not apply, %n failure(s)</source>
        <translation>
            <numerusform>%1: не применяется, %n невыполненное условие</numerusform>
            <numerusform>%1: не применяется, %n невыполненных условия</numerusform>
            <numerusform>%1: не применяется, %n невыполненных условий</numerusform>
        </translation>
    </message>
    <message>
        <source>derives %1: validity %2 in this state</source>
        <translation>выводит %1: в этом состоянии достоверность %2</translation>
    </message>
    <message>
        <source>derives %1: false in this state</source>
        <translation>выводит %1: в этом состоянии ложно</translation>
    </message>
    <message>
        <source>(explained above)</source>
        <translation>(объяснено выше)</translation>
    </message>
    <message>
        <source>no Action or Logic rule adds it</source>
        <translation>его не добавляет ни одно правило типа Действие или Логика</translation>
    </message>
    <message numerus="yes">
        <source>%n binding(s) of the rules that add it, none with validity %1; the most promising:</source>
        <translation>
            <numerusform>%n означивание правил, которые его добавляют, ни одного с достоверностью %1; самые перспективные:</numerusform>
            <numerusform>%n означивания правил, которые его добавляют, ни одного с достоверностью %1; самые перспективные:</numerusform>
            <numerusform>%n означиваний правил, которые его добавляют, ни одного с достоверностью %1; самые перспективные:</numerusform>
        </translation>
    </message>
    <message>
        <source>applies, but gives it validity %1 &lt; %2</source>
        <translation>применяется, но даёт ему достоверность %1 &lt; %2</translation>
    </message>
    <message>
        <source>missing: %1: no group of the context holds it, and no action changes it</source>
        <translation>отсутствует: %1: его нет ни в одной группе контекста, и ни одно действие его не меняет</translation>
    </message>
    <message>
        <source>below the threshold: %1 has validity %2 &lt; threshold %3, and no action changes it</source>
        <translation>ниже порога: у %1 достоверность %2 &lt; порог %3, и ни одно действие его не меняет</translation>
    </message>
    <message>
        <source>Goal threshold %1; the relaxed planning graph levels off at level %2.</source>
        <translation>Порог цели %1; ослабленный граф планирования стабилизируется на уровне %2.</translation>
    </message>
    <message>
        <source>%1: holds already, validity %2</source>
        <translation>%1: уже истинно, достоверность %2</translation>
    </message>
    <message>
        <source>%1: reachable at level %2 of the relaxed planning graph, validity %3</source>
        <translation>%1: достижимо на уровне %2 ослабленного графа планирования, достоверность %3</translation>
    </message>
    <message>
        <source>%1: unreachable: it reaches at most validity %2 &lt; %3</source>
        <translation>%1: недостижимо: достоверность не более %2 &lt; %3</translation>
    </message>
    <message>
        <source>%1: unreachable: it never holds</source>
        <translation>%1: недостижимо: никогда не бывает истинным</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>The editor of the RB-2 robot&apos;s semantic model.</source>
        <translation>Редактор семантической модели робота РБ-2.</translation>
    </message>
    <message>
        <source>The model file to open.</source>
        <translation>Файл модели, который нужно открыть.</translation>
    </message>
</context>
<context>
    <name>sema::ui::ChangeHistoryWidget</name>
    <message>
        <source>No element shown.</source>
        <translation>Элемент не выбран.</translation>
    </message>
    <message>
        <source>This database keeps no change history.</source>
        <translation>Эта база данных не ведёт журнал изменений.</translation>
    </message>
    <message>
        <source>Undo: %1</source>
        <translation>Отмена: %1</translation>
    </message>
    <message>
        <source>Redo: %1</source>
        <translation>Повтор: %1</translation>
    </message>
    <message>
        <source>%1
A bulk load: recorded without its rows, so it cannot be reverted.</source>
        <translation>%1
Массовая загрузка: записана без своих строк, поэтому её нельзя откатить.</translation>
    </message>
    <message>
        <source>Latest %1 of %2 changes</source>
        <translation>Последние %1 из %2 изменений</translation>
    </message>
    <message numerus="yes">
        <source>%n change(s)</source>
        <translation>
            <numerusform>%n изменение</numerusform>
            <numerusform>%n изменения</numerusform>
            <numerusform>%n изменений</numerusform>
        </translation>
    </message>
    <message>
        <source>Current element only</source>
        <translation>Только текущий элемент</translation>
    </message>
    <message>
        <source>Show only the changes of the element shown in the editor</source>
        <translation>Показывать только изменения элемента, открытого в редакторе</translation>
    </message>
    <message>
        <source>Revert Change</source>
        <translation>Откатить изменение</translation>
    </message>
    <message>
        <source>Undo the selected change as a new edit; refused if a later change touched the same rows</source>
        <translation>Отменить выбранное изменение новой правкой; откат не выполняется, если более позднее изменение затронуло те же строки</translation>
    </message>
    <message>
        <source>#</source>
        <translation>№</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Что</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>Кто</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Когда</translation>
    </message>
</context>
<context>
    <name>sema::ui::ClassGraphWidget</name>
    <message numerus="yes">
        <source>… %n more</source>
        <translation>
            <numerusform>… ещё %n</numerusform>
            <numerusform>… ещё %n</numerusform>
            <numerusform>… ещё %n</numerusform>
        </translation>
    </message>
    <message>
        <source>Depth:</source>
        <translation>Глубина:</translation>
    </message>
    <message>
        <source>How many levels of superclasses and subclasses to show</source>
        <translation>Сколько уровней надклассов и подклассов показывать</translation>
    </message>
    <message>
        <source>Export SVG…</source>
        <translation>Экспорт SVG…</translation>
    </message>
    <message>
        <source>Save the graph as an SVG file</source>
        <translation>Сохранить граф в файл SVG</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>Экспорт PNG…</translation>
    </message>
    <message>
        <source>Save the graph as a PNG image</source>
        <translation>Сохранить граф как изображение PNG</translation>
    </message>
    <message>
        <source>The graph could not be drawn.
%1</source>
        <translation>Не удалось построить граф.
%1</translation>
    </message>
    <message>
        <source>classification</source>
        <translation>классификация</translation>
    </message>
    <message>
        <source>Select a term, a predicate or a rule to see its place in the classification</source>
        <translation>Выберите терм, предикат или правило, чтобы увидеть его место в классификации</translation>
    </message>
</context>
<context>
    <name>sema::ui::Document</name>
    <message>
        <source>This database is in the paper&apos;s schema, written by another tool. Sema shows it as it is; save it as a Sema model to edit it.</source>
        <translation>Эта база данных в схеме статьи записана другой программой. Sema показывает её как есть; чтобы её редактировать, сохраните её как модель Sema.</translation>
    </message>
    <message>
        <source>You may not write to this file (or to its folder, where SQLite keeps its journal), so it is open read-only.</source>
        <translation>У вас нет прав на запись в этот файл (или в его папку, где SQLite хранит журнал), поэтому он открыт только для чтения.</translation>
    </message>
    <message>
        <source>Sema model</source>
        <translation>модель Sema</translation>
    </message>
    <message>
        <source>the paper&apos;s robot schema (from another tool, or an older Sema)</source>
        <translation>схема робота из статьи (файл другой программы или старой версии Sema)</translation>
    </message>
    <message>
        <source>This file holds triggers or views that Sema does not make (%1). They would run on every edit, so it is open read-only.</source>
        <translation>В файле есть триггеры или представления, которых Sema не создаёт (%1). Они срабатывали бы при каждом изменении, поэтому файл открыт только для чтения.</translation>
    </message>
    <message>
        <source>This model was made by an older Sema and could not be brought up to date for editing (%1), so it is open read-only. Open it again to retry.</source>
        <translation>Эта модель создана более старой версией Sema, и её не удалось обновить для редактирования (%1), поэтому она открыта только для чтения. Откройте её снова, чтобы повторить попытку.</translation>
    </message>
</context>
<context>
    <name>sema::ui::ElementEditor</name>
    <message>
        <source>New predicate</source>
        <translation>Новый предикат</translation>
    </message>
    <message>
        <source>New rule</source>
        <translation>Новое правило</translation>
    </message>
    <message>
        <source>New script</source>
        <translation>Новый сценарий</translation>
    </message>
    <message>
        <source>New task</source>
        <translation>Новая задача</translation>
    </message>
    <message>
        <source>Write it in the paper&apos;s notation; Ctrl+Enter creates it.</source>
        <translation>Запишите элемент в нотации статьи; Ctrl+Enter создаёт его.</translation>
    </message>
</context>
<context>
    <name>sema::ui::FactList</name>
    <message>
        <source>No facts.</source>
        <translation>Фактов нет.</translation>
    </message>
    <message>
        <source>Add Fact</source>
        <translation>Добавить факт</translation>
    </message>
    <message>
        <source>control</source>
        <translation>контроль</translation>
    </message>
    <message>
        <source>A control fact (* in the notation): also watched during the next step</source>
        <translation>Контрольный факт (* в нотации): проверяется и во время следующего шага</translation>
    </message>
    <message>
        <source>Remove this fact</source>
        <translation>Удалить этот факт</translation>
    </message>
</context>
<context>
    <name>sema::ui::FactPicker</name>
    <message>
        <source>Add</source>
        <translation>Добавить</translation>
    </message>
    <message>
        <source>Predicate: type its name</source>
        <translation>Предикат: введите имя</translation>
    </message>
    <message>
        <source>The fact&apos;s predicate; its slots appear next to it</source>
        <translation>Предикат факта; его слоты появятся рядом</translation>
    </message>
    <message>
        <source>Slot %1: %2 or a term below it</source>
        <translation>Слот %1: %2 или терм ниже него</translation>
    </message>
    <message>
        <source>Choose the fact&apos;s predicate.</source>
        <translation>Выберите предикат факта.</translation>
    </message>
    <message>
        <source>There is no predicate “%1”.</source>
        <translation>Нет предиката «%1».</translation>
    </message>
    <message>
        <source>%1 has no slots: no fact can state it.</source>
        <translation>У предиката %1 нет слотов: факт на его основе невозможен.</translation>
    </message>
    <message>
        <source>Slot %1 (%2): %3</source>
        <translation>Слот %1 (%2): %3</translation>
    </message>
</context>
<context>
    <name>sema::ui::Graphviz</name>
    <message>
        <source>Graphviz could not start</source>
        <translation>Не удалось запустить Graphviz</translation>
    </message>
    <message>
        <source>Graphviz could not read the graph</source>
        <translation>Graphviz не смог прочитать граф</translation>
    </message>
    <message>
        <source>Graphviz could not lay out the graph</source>
        <translation>Graphviz не смог разместить граф</translation>
    </message>
    <message>
        <source>Graphviz could not render the graph as SVG</source>
        <translation>Graphviz не смог отрисовать граф в SVG</translation>
    </message>
</context>
<context>
    <name>sema::ui::GroupForm</name>
    <message>
        <source>Set for Selected</source>
        <translation>Задать выбранным</translation>
    </message>
    <message>
        <source>Remove from Group</source>
        <translation>Убрать из группы</translation>
    </message>
    <message>
        <source>Filter by predicate or term</source>
        <translation>Предикат или терм</translation>
    </message>
    <message>
        <source>100: a fact; 0: false; in between: an assumption</source>
        <translation>100 — факт, 0 — ложно, между ними — предположение</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Имя:</translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation>&amp;Описание:</translation>
    </message>
    <message>
        <source>&amp;Validity:</source>
        <translation>&amp;Достоверность:</translation>
    </message>
    <message>
        <source>Add to Group</source>
        <translation>Добавить в группу</translation>
    </message>
    <message>
        <source>A fact to add, with the validity chosen above</source>
        <translation>Факт, который будет добавлен с достоверностью, выбранной выше</translation>
    </message>
    <message numerus="yes">
        <source>Set validity of %n prop(s) in %1 to %2</source>
        <translation>
            <numerusform>Задать достоверность %n высказывания в группе %1: %2</numerusform>
            <numerusform>Задать достоверность %n высказываний в группе %1: %2</numerusform>
            <numerusform>Задать достоверность %n высказываний в группе %1: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>Add %1 to %2 with validity %3</source>
        <translation>Добавить %1 в группу %2 с достоверностью %3</translation>
    </message>
    <message>
        <source>%1 is already in %2</source>
        <translation>%1 уже входит в группу %2</translation>
    </message>
    <message numerus="yes">
        <source>Remove %n prop(s) from %1</source>
        <translation>
            <numerusform>Убрать %n высказывание из группы %1</numerusform>
            <numerusform>Убрать %n высказывания из группы %1</numerusform>
            <numerusform>Убрать %n высказываний из группы %1</numerusform>
        </translation>
    </message>
    <message>
        <source>What the situation is (up to 255 characters)</source>
        <translation>Какую ситуацию описывает группа (до 255 символов)</translation>
    </message>
</context>
<context>
    <name>sema::ui::GroupPropsModel</name>
    <message>
        <source>fact</source>
        <translation>факт</translation>
    </message>
    <message>
        <source>false</source>
        <translation>ложно</translation>
    </message>
    <message>
        <source>assumption</source>
        <translation>предположение</translation>
    </message>
    <message>
        <source>Prop</source>
        <translation>Высказывание</translation>
    </message>
    <message>
        <source>Validity</source>
        <translation>Достоверность</translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation>Смысл</translation>
    </message>
</context>
<context>
    <name>sema::ui::MainWindow</name>
    <message>
        <source>Navigator</source>
        <translation>Навигатор</translation>
    </message>
    <message>
        <source>Read-only</source>
        <translation>Только чтение</translation>
    </message>
    <message>
        <source>Open a model with File ▸ Open… or drop a .db file here.</source>
        <translation>Откройте модель: Файл ▸ Открыть… или перетащите сюда файл .db.</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Открыть…</translation>
    </message>
    <message>
        <source>Open a model file</source>
        <translation>Открыть файл модели</translation>
    </message>
    <message>
        <source>&amp;Close Model</source>
        <translation>&amp;Закрыть модель</translation>
    </message>
    <message>
        <source>Close the open model</source>
        <translation>Закрыть открытую модель</translation>
    </message>
    <message>
        <source>&amp;Reload</source>
        <translation>Пере&amp;читать</translation>
    </message>
    <message>
        <source>Read the model file again (after sema-cli changed it)</source>
        <translation>Прочитать файл модели заново (после изменений через sema-cli)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Выход</translation>
    </message>
    <message>
        <source>Quit Sema</source>
        <translation>Выйти из Sema</translation>
    </message>
    <message>
        <source>&amp;Clear Recent Files</source>
        <translation>О&amp;чистить список</translation>
    </message>
    <message>
        <source>&amp;English Notation Keywords</source>
        <translation>&amp;Английские ключевые слова нотации</translation>
    </message>
    <message>
        <source>Print the notation with English keywords (Action:, Precondition:) instead of the paper&apos;s Russian ones</source>
        <translation>Печатать нотацию с английскими ключевыми словами (Action:, Precondition:) вместо русских, как в статье</translation>
    </message>
    <message>
        <source>&amp;About Sema</source>
        <translation>&amp;О программе Sema</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>О &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <source>Recent &amp;Files</source>
        <translation>&amp;Недавние файлы</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Вид</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation>Основная панель</translation>
    </message>
    <message>
        <source>No Recent Files</source>
        <translation>Нет недавних файлов</translation>
    </message>
    <message>
        <source>Opened %1 read-only.</source>
        <translation>Файл %1 открыт только для чтения.</translation>
    </message>
    <message>
        <source>Cannot Open Model</source>
        <translation>Не удалось открыть модель</translation>
    </message>
    <message>
        <source>“%1” could not be opened as a model.</source>
        <translation>Файл «%1» не удалось открыть как модель.</translation>
    </message>
    <message>
        <source>Open Model</source>
        <translation>Открыть модель</translation>
    </message>
    <message>
        <source>Sema models (*.db *.sqlite *.sqlite3 *.sema);;All files (*)</source>
        <translation>Модели Sema (*.db *.sqlite *.sqlite3 *.sema);;Все файлы (*)</translation>
    </message>
    <message>
        <source>%1[*] — Sema</source>
        <translation>%1[*] — Sema</translation>
    </message>
    <message>
        <source>About Sema</source>
        <translation>О программе Sema</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Sema %1&lt;/h3&gt;&lt;p&gt;An editor for the semantic model of the RB-2 service robot: its terms, predicates, facts, rules and plans.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Sema %1&lt;/h3&gt;&lt;p&gt;Редактор семантической модели сервисного робота РБ-2: термов, предикатов, фактов, правил и планов.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;The model, its database and its notation follow Davydov and Platonov, Keldysh Institute of Applied Mathematics, preprint 2017-7.&lt;/p&gt;&lt;p&gt;Built with Qt %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Модель, её база данных и нотация следуют препринту О.И. Давыдова и А.К. Платонова, ИПМ им. М.В. Келдыша, препринт № 7, 2017.&lt;/p&gt;&lt;p&gt;Собрано с Qt %1.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Save as Sema Model…</source>
        <translation>Сохранить как модель Sema…</translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation>&lt;исходное состояние&gt;</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n ошибка</numerusform>
            <numerusform>%n ошибки</numerusform>
            <numerusform>%n ошибок</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n предупреждение</numerusform>
            <numerusform>%n предупреждения</numerusform>
            <numerusform>%n предупреждений</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Check Whole Model</source>
        <translation>&amp;Проверить всю модель</translation>
    </message>
    <message>
        <source>Run every consistency check again, in the background</source>
        <translation>Заново выполнить все проверки согласованности в фоновом режиме</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>Н&amp;астройки…</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Отменить</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Повторить</translation>
    </message>
    <message>
        <source>Re&amp;name</source>
        <translation>Переи&amp;меновать</translation>
    </message>
    <message>
        <source>Rename the element shown; every place that uses it follows</source>
        <translation>Переименовать показанный элемент; все места, где он используется, обновятся</translation>
    </message>
    <message>
        <source>&amp;Delete Element</source>
        <translation>&amp;Удалить элемент</translation>
    </message>
    <message>
        <source>Delete the selected element (Undo brings it back)</source>
        <translation>Удалить выбранный элемент (отмена вернёт его)</translation>
    </message>
    <message>
        <source>&amp;Find in Navigator</source>
        <translation>&amp;Найти в навигаторе</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Назад</translation>
    </message>
    <message>
        <source>&amp;Forward</source>
        <translation>&amp;Вперёд</translation>
    </message>
    <message>
        <source>New &amp;Term</source>
        <translation>Новый &amp;терм</translation>
    </message>
    <message>
        <source>New &amp;Group</source>
        <translation>Новая &amp;группа</translation>
    </message>
    <message>
        <source>New &amp;Predicate</source>
        <translation>Новый &amp;предикат</translation>
    </message>
    <message>
        <source>New &amp;Logic Rule</source>
        <translation>Новое правило типа &amp;Логика</translation>
    </message>
    <message>
        <source>New &amp;Action Rule</source>
        <translation>Новое правило типа &amp;Действие</translation>
    </message>
    <message>
        <source>New &amp;Event Rule</source>
        <translation>Новое правило типа &amp;Событие</translation>
    </message>
    <message>
        <source>New &amp;Script</source>
        <translation>Новый сце&amp;нарий</translation>
    </message>
    <message>
        <source>New Tas&amp;k</source>
        <translation>Новая &amp;задача</translation>
    </message>
    <message>
        <source>Write the new element in the paper&apos;s notation; Ctrl+Enter creates it</source>
        <translation>Записать новый элемент в нотации статьи; Ctrl+Enter создаёт его</translation>
    </message>
    <message>
        <source>Problems</source>
        <translation>Проблемы</translation>
    </message>
    <message>
        <source>Tables</source>
        <translation>Таблицы</translation>
    </message>
    <message>
        <source>Graph</source>
        <translation>Граф</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>История изменений</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Экспорт</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Правка</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Создать</translation>
    </message>
    <message>
        <source>&amp;Go</source>
        <translation>П&amp;ереход</translation>
    </message>
    <message>
        <source>&amp;Model</source>
        <translation>&amp;Модель</translation>
    </message>
    <message>
        <source>Cannot Undo or Redo</source>
        <translation>Не удалось отменить или повторить</translation>
    </message>
    <message>
        <source>The model file refused the change.</source>
        <translation>Файл модели не принял изменение.</translation>
    </message>
    <message>
        <source>Cannot Delete</source>
        <translation>Не удалось удалить</translation>
    </message>
    <message>
        <source>The element was not deleted.</source>
        <translation>Элемент не удалён.</translation>
    </message>
    <message>
        <source>%1. Undo (%2) brings it back.</source>
        <translation>%1 — выполнено. Отменить: %2.</translation>
    </message>
    <message>
        <source>Move %1 from %2 to %3</source>
        <translation>Сменить надкласс %1: %2 → %3</translation>
    </message>
    <message>
        <source>Cannot Classify</source>
        <translation>Не удалось изменить классификацию</translation>
    </message>
    <message>
        <source>%1 was not made a subclass of %2.</source>
        <translation>%1 не удалось сделать подклассом %2.</translation>
    </message>
    <message>
        <source>New-term</source>
        <translation>Новый-терм</translation>
    </message>
    <message>
        <source>New-group</source>
        <translation>Новая-группа</translation>
    </message>
    <message>
        <source>Create term %1</source>
        <translation>Создать терм %1</translation>
    </message>
    <message>
        <source>Cannot Create</source>
        <translation>Не удалось создать</translation>
    </message>
    <message>
        <source>The element was not created.</source>
        <translation>Элемент не создан.</translation>
    </message>
    <message>
        <source>&amp;New Model…</source>
        <translation>&amp;Создать модель…</translation>
    </message>
    <message>
        <source>Create an empty model file</source>
        <translation>Создать пустой файл модели</translation>
    </message>
    <message>
        <source>&amp;Import Notation…</source>
        <translation>&amp;Импорт нотации…</translation>
    </message>
    <message>
        <source>Add the terms, facts, rules and plans of a text file to the model (undoable)</source>
        <translation>Добавить в модель термы, факты, правила и планы из текстового файла (можно отменить)</translation>
    </message>
    <message>
        <source>&amp;Robot Database…</source>
        <translation>&amp;База данных робота…</translation>
    </message>
    <message>
        <source>Write the database the robot reads</source>
        <translation>Записать базу данных, которую читает робот</translation>
    </message>
    <message>
        <source>&amp;Text Notation…</source>
        <translation>&amp;Текст в нотации…</translation>
    </message>
    <message>
        <source>Write the whole model in the paper&apos;s notation</source>
        <translation>Записать всю модель в нотации статьи</translation>
    </message>
    <message>
        <source>Save as Sema &amp;Model…</source>
        <translation>Сохранить как &amp;модель Sema…</translation>
    </message>
    <message>
        <source>Copy a database in the paper&apos;s schema to a new Sema model you can edit</source>
        <translation>Скопировать базу данных в схеме статьи в новую модель Sema, которую можно редактировать</translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation>Файл %1 открыт.</translation>
    </message>
    <message>
        <source>%1 already exists; a new model needs a new file.</source>
        <translation>Файл %1 уже существует; для новой модели нужен новый файл.</translation>
    </message>
    <message>
        <source>No model is open for editing.</source>
        <translation>Нет модели, открытой для редактирования.</translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation>Импортировать %1</translation>
    </message>
    <message>
        <source>Imported %1: %2 terms, %3 facts, %4 rules.</source>
        <translation>Импортирован файл %1 (термов: %2, фактов: %3, правил: %4).</translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s): %1</source>
        <translation>
            <numerusform>%n предупреждение: %1</numerusform>
            <numerusform>%n предупреждения: %1</numerusform>
            <numerusform>%n предупреждений: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>No model is open.</source>
        <translation>Модель не открыта.</translation>
    </message>
    <message>
        <source>Wrote the robot database %1: %2 terms, %3 rules, %4 scripts.</source>
        <translation>Записана база данных робота %1 (термов: %2, правил: %3, сценариев: %4).</translation>
    </message>
    <message>
        <source>%1 already exists; choose a new file.</source>
        <translation>Файл %1 уже существует; выберите новый файл.</translation>
    </message>
    <message>
        <source>New Model</source>
        <translation>Новая модель</translation>
    </message>
    <message>
        <source>model.db</source>
        <translation>model.db</translation>
    </message>
    <message>
        <source>Cannot Create Model</source>
        <translation>Не удалось создать модель</translation>
    </message>
    <message>
        <source>“%1” exists and could not be moved to the trash.</source>
        <translation>Файл «%1» уже существует, и его не удалось переместить в корзину.</translation>
    </message>
    <message>
        <source>The new model was not created.</source>
        <translation>Новая модель не создана.</translation>
    </message>
    <message>
        <source>Import Notation</source>
        <translation>Импорт нотации</translation>
    </message>
    <message>
        <source>Notation text (*.txt *.sema.txt);;All files (*)</source>
        <translation>Текст в нотации (*.txt *.sema.txt);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Cannot Import</source>
        <translation>Не удалось импортировать</translation>
    </message>
    <message>
        <source>Nothing from “%1” was added to the model.</source>
        <translation>Из файла «%1» в модель ничего не добавлено.</translation>
    </message>
    <message>
        <source>Export Text Notation</source>
        <translation>Экспорт текста в нотации</translation>
    </message>
    <message>
        <source>Notation text (*.txt)</source>
        <translation>Текст в нотации (*.txt)</translation>
    </message>
    <message>
        <source>Cannot Export</source>
        <translation>Не удалось экспортировать</translation>
    </message>
    <message>
        <source>The notation was not written.</source>
        <translation>Текст в нотации не записан.</translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>Записан файл %1.</translation>
    </message>
    <message>
        <source>Export Robot Database</source>
        <translation>Экспорт базы данных робота</translation>
    </message>
    <message>
        <source>Robot database (*.db)</source>
        <translation>База данных робота (*.db)</translation>
    </message>
    <message>
        <source>The robot database must be another file than the model.</source>
        <translation>База данных робота должна быть другим файлом, не файлом модели.</translation>
    </message>
    <message>
        <source>The robot database was not written.</source>
        <translation>База данных робота не записана.</translation>
    </message>
    <message>
        <source>Save as Sema Model</source>
        <translation>Сохранить как модель Sema</translation>
    </message>
    <message>
        <source>Cannot Save</source>
        <translation>Не удалось сохранить</translation>
    </message>
    <message>
        <source>No Sema model was written.</source>
        <translation>Модель Sema не записана.</translation>
    </message>
    <message>
        <source>&amp;Undo: %1</source>
        <translation>&amp;Отменить: %1</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Отменить</translation>
    </message>
    <message>
        <source>Undo: %1</source>
        <translation>Отменить: %1</translation>
    </message>
    <message>
        <source>&amp;Redo: %1</source>
        <translation>&amp;Повторить: %1</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Повторить</translation>
    </message>
    <message>
        <source>Redo: %1</source>
        <translation>Повторить: %1</translation>
    </message>
    <message numerus="yes">
        <source>The model has %n error(s) the robot would act on; not exported. The first: %1</source>
        <translation>
            <numerusform>В модели %n ошибка, на которую будет опираться робот; экспорт не выполнен. Первая: %1</numerusform>
            <numerusform>В модели %n ошибки, на которые будет опираться робот; экспорт не выполнен. Первая: %1</numerusform>
            <numerusform>В модели %n ошибок, на которые будет опираться робот; экспорт не выполнен. Первая: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>The model could not be checked.</source>
        <translation>Модель не удалось проверить.</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more.</source>
        <translation>
            <numerusform>… и ещё %n.</numerusform>
            <numerusform>… и ещё %n.</numerusform>
            <numerusform>… и ещё %n.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The model has %n error(s) the robot would act on.</source>
        <translation>
            <numerusform>В модели %n ошибка, на которую будет опираться робот.</numerusform>
            <numerusform>В модели %n ошибки, на которые будет опираться робот.</numerusform>
            <numerusform>В модели %n ошибок, на которые будет опираться робот.</numerusform>
        </translation>
    </message>
    <message>
        <source>Fix them first, or export anyway.</source>
        <translation>Сначала исправьте их или всё равно выполните экспорт.</translation>
    </message>
    <message>
        <source>Show Problems</source>
        <translation>Показать проблемы</translation>
    </message>
    <message>
        <source>Export Anyway</source>
        <translation>Всё равно экспортировать</translation>
    </message>
    <message>
        <source>&amp;Plan Debugger…</source>
        <translation>&amp;Отладчик планов…</translation>
    </message>
    <message>
        <source>Plan for a goal, see why the robot plans what it plans, and explore states</source>
        <translation>Построить план для цели, понять, почему робот планирует именно так, и исследовать состояния</translation>
    </message>
    <message numerus="yes">
        <source>%n task(s) failing</source>
        <translation>
            <numerusform>%n задача не выполняется</numerusform>
            <numerusform>%n задачи не выполняются</numerusform>
            <numerusform>%n задач не выполняются</numerusform>
        </translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>Задачи</translation>
    </message>
    <message>
        <source>Waiting: %1 is being written by another program…</source>
        <translation>Ожидание: %1 сейчас записывает другая программа…</translation>
    </message>
    <message>
        <source>Another program changed the model; the views show it as it is now. Text you had not applied is kept.</source>
        <translation>Другая программа изменила модель; все виды показывают её такой, какая она сейчас. Не применённый вами текст сохранён.</translation>
    </message>
    <message>
        <source>Open from &amp;Server…</source>
        <translation>Открыть с &amp;сервера…</translation>
    </message>
    <message>
        <source>Open a model a team shares on a PostgreSQL server</source>
        <translation>Открыть модель, общую для команды, на сервере PostgreSQL</translation>
    </message>
    <message>
        <source>Open from Server</source>
        <translation>Открыть с сервера</translation>
    </message>
    <message>
        <source>The model&apos;s connection, as postgresql://USER@HOST:PORT/DATABASE?model=NAME.
The password comes from your ~/.pgpass file; do not type it here.</source>
        <translation>Подключение к модели: postgresql://ПОЛЬЗОВАТЕЛЬ@СЕРВЕР:ПОРТ/БАЗА?model=ИМЯ.
Пароль берётся из вашего файла ~/.pgpass; не вводите его здесь.</translation>
    </message>
    <message>
        <source>“%1” is not a server connection.</source>
        <translation>«%1» — не подключение к серверу.</translation>
    </message>
    <message>
        <source>A connection starts with postgresql://; open a model file with Open…</source>
        <translation>Подключение начинается с postgresql://; файл модели открывается через «Открыть…»</translation>
    </message>
    <message>
        <source>The connection is not valid.</source>
        <translation>Подключение записано неверно.</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Пароль</translation>
    </message>
    <message>
        <source>The server refused the password. Password for %1:</source>
        <translation>Сервер не принял пароль. Пароль для %1:</translation>
    </message>
    <message>
        <source>The server asks for a password. Password for %1:</source>
        <translation>Сервер просит пароль. Пароль для %1:</translation>
    </message>
    <message>
        <source>Change History</source>
        <translation>Журнал изменений</translation>
    </message>
    <message>
        <source>Cannot Revert</source>
        <translation>Не удалось откатить</translation>
    </message>
    <message>
        <source>Change #%1 was not reverted.</source>
        <translation>Изменение №%1 не откачено.</translation>
    </message>
</context>
<context>
    <name>sema::ui::MonteCarloChart</name>
    <message>
        <source>Success rate %1% (%2 of %3 runs)</source>
        <translation>Доля успехов %1% (%2 из %3 прогонов)</translation>
    </message>
    <message>
        <source>Monte Carlo: run the plan from many seeds to see how often it reaches the goal, and which facts make it fail</source>
        <translation>Монте-Карло: прогнать план со многими зёрнами, чтобы увидеть, как часто он достигает цели и какие факты приводят к отказу</translation>
    </message>
    <message>
        <source>reached</source>
        <translation>цель достигнута</translation>
    </message>
    <message>
        <source>not reached</source>
        <translation>цель не достигнута</translation>
    </message>
    <message>
        <source>no plan</source>
        <translation>плана нет</translation>
    </message>
    <message>
        <source>replan limit</source>
        <translation>предел перепланирований</translation>
    </message>
    <message>
        <source>Mean steps %1, mean replans %2; seeds %3–%4; %5 ms</source>
        <translation>В среднем шагов %1, перепланирований %2; зёрна %3–%4; %5 мс</translation>
    </message>
    <message>
        <source>(cancelled after %1 of %2 runs)</source>
        <translation>(отменено после %1 из %2 прогонов)</translation>
    </message>
    <message>
        <source>No fact was ever found false.</source>
        <translation>Ни один факт ни разу не оказался ложным.</translation>
    </message>
    <message>
        <source>Facts that most often caused a failure</source>
        <translation>Факты, чаще всего приводившие к отказу</translation>
    </message>
    <message>
        <source>%1 failure(s) in %2 run(s), %3 not reached; validity %4</source>
        <translation>отказов: %1, прогонов: %2, цель не достигнута: %3; достоверность %4</translation>
    </message>
    <message>
        <source>false</source>
        <translation>ложно</translation>
    </message>
    <message>
        <source>… and %1 more (Copy Report has them all)</source>
        <translation>… и ещё %1 (полный список — в «Копировать отчёт»)</translation>
    </message>
</context>
<context>
    <name>sema::ui::Navigator</name>
    <message>
        <source>Property</source>
        <translation>Свойство</translation>
    </message>
    <message>
        <source>Classification</source>
        <translation>Классификация</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Состояние</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Позиция</translation>
    </message>
    <message>
        <source>Part of</source>
        <translation>Принадлежность</translation>
    </message>
    <message>
        <source>Type %1</source>
        <translation>Тип %1</translation>
    </message>
    <message>
        <source>Logic</source>
        <translation>Логика</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Действие</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Событие</translation>
    </message>
    <message>
        <source>Filter terms</source>
        <translation>Фильтр термов</translation>
    </message>
    <message>
        <source>Filter predicates</source>
        <translation>Фильтр предикатов</translation>
    </message>
    <message>
        <source>Filter groups</source>
        <translation>Фильтр групп</translation>
    </message>
    <message>
        <source>Filter rules</source>
        <translation>Фильтр правил</translation>
    </message>
    <message>
        <source>Filter scripts</source>
        <translation>Фильтр сценариев</translation>
    </message>
    <message>
        <source>Filter tasks</source>
        <translation>Фильтр задач</translation>
    </message>
    <message>
        <source>Terms</source>
        <translation>Термы</translation>
    </message>
    <message>
        <source>Predicates</source>
        <translation>Предикаты</translation>
    </message>
    <message>
        <source>Groups</source>
        <translation>Группы</translation>
    </message>
    <message>
        <source>Rules</source>
        <translation>Правила</translation>
    </message>
    <message>
        <source>Scripts</source>
        <translation>Сценарии</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>Задачи</translation>
    </message>
    <message>
        <source>No term matches “%1”.</source>
        <translation>Нет термов, содержащих «%1».</translation>
    </message>
    <message numerus="yes">
        <source>%n term(s) match.</source>
        <translation>
            <numerusform>Подходит %n терм.</numerusform>
            <numerusform>Подходят %n терма.</numerusform>
            <numerusform>Подходят %n термов.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n terms match; the tree shows %1 of them. Type more to narrow it.</source>
        <translation>
            <numerusform>Подходит %n терм; в дереве показаны %1 из них. Уточните фильтр.</numerusform>
            <numerusform>Подходят %n терма; в дереве показаны %1 из них. Уточните фильтр.</numerusform>
            <numerusform>Подходят %n термов; в дереве показаны %1 из них. Уточните фильтр.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::NotationPane</name>
    <message>
        <source>&amp;Apply</source>
        <translation>Приме&amp;нить</translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation>Сб&amp;росить</translation>
    </message>
    <message>
        <source>Apply the text to the model as one undoable edit (Ctrl+Enter)</source>
        <translation>Применить текст к модели одним изменением, которое можно отменить (Ctrl+Enter)</translation>
    </message>
    <message>
        <source>Show the element as it is in the model again</source>
        <translation>Снова показать элемент таким, как он записан в модели</translation>
    </message>
    <message>
        <source>Apply Text</source>
        <translation>Применить текст</translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <translation>%1 (в группе %2)</translation>
    </message>
    <message>
        <source>also a subclass of %1: edit those in the group or the form</source>
        <translation>также подкласс %1: эти связи правьте в группе или в форме</translation>
    </message>
    <message>
        <source>A new element: edit the text, then Ctrl+Enter creates it.</source>
        <translation>Новый элемент: отредактируйте текст, затем Ctrl+Enter создаст его.</translation>
    </message>
    <message>
        <source>The element was changed elsewhere; your text is kept. Revert to see the model&apos;s version.</source>
        <translation>Элемент изменён в другом месте; ваш текст сохранён. Нажмите «Сбросить», чтобы увидеть версию из модели.</translation>
    </message>
    <message>
        <source>Ctrl+Enter applies the text.</source>
        <translation>Ctrl+Enter применяет текст.</translation>
    </message>
    <message>
        <source>Applied: %1</source>
        <translation>Применено: %1</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n fact(s): too many to show as text. Edit them in the table above; File ▸ Export ▸ Text Notation writes them all.</source>
        <translation>
            <numerusform>В группе %1 %n факт: слишком много, чтобы показать текстом. Правьте их в таблице выше; Файл ▸ Экспорт ▸ Текст в нотации записывает их все.</numerusform>
            <numerusform>В группе %1 %n факта: слишком много, чтобы показать текстом. Правьте их в таблице выше; Файл ▸ Экспорт ▸ Текст в нотации записывает их все.</numerusform>
            <numerusform>В группе %1 %n фактов: слишком много, чтобы показать текстом. Правьте их в таблице выше; Файл ▸ Экспорт ▸ Текст в нотации записывает их все.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::PlanDebugger</name>
    <message>
        <source>Add a goal first: the facts the plan must make true.</source>
        <translation>Сначала добавьте цель — факты, которые план должен сделать истинными.</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Планирование…</translation>
    </message>
    <message>
        <source>Planning… (Esc cancels)</source>
        <translation>Планирование… (Esc — отмена)</translation>
    </message>
    <message>
        <source>Planning was cancelled.</source>
        <translation>Планирование отменено.</translation>
    </message>
    <message>
        <source>Grounding the rules…</source>
        <translation>Означивание правил…</translation>
    </message>
    <message>
        <source>Planning: level %1 of the planning graph… (Esc cancels)</source>
        <translation>Планирование: уровень %1 графа планирования… (Esc — отмена)</translation>
    </message>
    <message>
        <source>Choose a task, or a context and a goal, then Plan (F5).</source>
        <translation>Выберите задачу или контекст и цель, затем нажмите «Планировать» (F5).</translation>
    </message>
    <message>
        <source>Open a model to plan in it.</source>
        <translation>Откройте модель, чтобы планировать в ней.</translation>
    </message>
    <message>
        <source>The Why Not? tab says why.</source>
        <translation>Причину покажет вкладка «Почему нет?».</translation>
    </message>
    <message>
        <source>(the model changed since: Plan again to update)</source>
        <translation>(модель с тех пор изменилась: запустите планирование снова, чтобы обновить)</translation>
    </message>
    <message>
        <source>No planning graph was built: a goal can never hold.</source>
        <translation>Граф планирования не построен: одна из целей никогда не станет истинной.</translation>
    </message>
    <message numerus="yes">
        <source>%n level(s) built</source>
        <translation>
            <numerusform>построен %n уровень</numerusform>
            <numerusform>построено %n уровня</numerusform>
            <numerusform>построено %n уровней</numerusform>
        </translation>
    </message>
    <message>
        <source>levels off at %1</source>
        <translation>стабилизация на уровне %1</translation>
    </message>
    <message>
        <source>ground: %1 facts, %2 actions; only what leads to the goal is drawn</source>
        <translation>после означивания: фактов %1, действий %2; показано только то, что ведёт к цели</translation>
    </message>
    <message>
        <source>The graph could not be drawn: %1</source>
        <translation>Не удалось построить граф: %1</translation>
    </message>
    <message>
        <source>planning-graph</source>
        <translation>граф-планирования</translation>
    </message>
    <message>
        <source>There is no plan to save: plan first.</source>
        <translation>Нет плана для сохранения: сначала выполните планирование.</translation>
    </message>
    <message>
        <source>A script named “%1” exists already: choose another name.</source>
        <translation>Сценарий с именем «%1» уже есть: выберите другое имя.</translation>
    </message>
    <message>
        <source>The plan&apos;s text has no name to replace.</source>
        <translation>В тексте плана нет имени, которое можно заменить.</translation>
    </message>
    <message>
        <source>Saved the plan as script %1.</source>
        <translation>План сохранён как сценарий %1.</translation>
    </message>
    <message>
        <source>No model is open.</source>
        <translation>Модель не открыта.</translation>
    </message>
    <message>
        <source>A task needs a goal: add the facts the plan must make true.</source>
        <translation>Задаче нужна цель: добавьте факты, которые план должен сделать истинными.</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>A task named “%1” exists already: choose another name.</source>
        <translation>Задача с именем «%1» уже есть: выберите другое имя.</translation>
    </message>
    <message>
        <source>Saved the goal and context as task %1.</source>
        <translation>Цель и контекст сохранены как задача %1.</translation>
    </message>
    <message>
        <source>Plan Debugger</source>
        <translation>Отладчик планов</translation>
    </message>
    <message>
        <source>Goal and Context</source>
        <translation>Цель и контекст</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>План</translation>
    </message>
    <message>
        <source>Plan Graph</source>
        <translation>Граф плана</translation>
    </message>
    <message>
        <source>Planning Graph</source>
        <translation>Граф планирования</translation>
    </message>
    <message>
        <source>Why Not?</source>
        <translation>Почему нет?</translation>
    </message>
    <message>
        <source>State Explorer</source>
        <translation>Исследование состояний</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Симуляция</translation>
    </message>
    <message>
        <source>Show &amp;mutexes</source>
        <translation>Показывать &amp;мьютексы</translation>
    </message>
    <message>
        <source>Join the pairs of drawn facts (and actions) that cannot hold (or be done) together at a level</source>
        <translation>Соединить пары показанных фактов (и действий), которые не могут быть истинны (или выполняться) одновременно на одном уровне</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;Планировать</translation>
    </message>
    <message>
        <source>Plan for the goal in the context (F5)</source>
        <translation>Построить план для цели в контексте (F5)</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Отмена</translation>
    </message>
    <message>
        <source>Stop planning (Esc)</source>
        <translation>Остановить планирование (Esc)</translation>
    </message>
    <message>
        <source>Save as &amp;Script</source>
        <translation>Сохранить как &amp;сценарий</translation>
    </message>
    <message>
        <source>Save the plan as a Script of the model, one undoable edit (Ctrl+S)</source>
        <translation>Сохранить план как сценарий модели одним изменением, которое можно отменить (Ctrl+S)</translation>
    </message>
    <message>
        <source>Save as &amp;Task</source>
        <translation>Сохранить как &amp;задачу</translation>
    </message>
    <message>
        <source>Save the goal and the context as a Task, the model&apos;s regression test (Ctrl+Shift+S)</source>
        <translation>Сохранить цель и контекст как задачу — регрессионный тест модели (Ctrl+Shift+S)</translation>
    </message>
    <message>
        <source>&amp;Copy Plan</source>
        <translation>&amp;Копировать план</translation>
    </message>
    <message>
        <source>Copy the plan in the paper&apos;s notation (Ctrl+Shift+C)</source>
        <translation>Скопировать план в нотации статьи (Ctrl+Shift+C)</translation>
    </message>
    <message>
        <source>Export S&amp;VG…</source>
        <translation>&amp;Экспорт SVG…</translation>
    </message>
    <message>
        <source>Export P&amp;NG…</source>
        <translation>Экспо&amp;рт PNG…</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>Открыть %1</translation>
    </message>
    <message>
        <source>Why Not? for %1</source>
        <translation>Почему нет? для %1</translation>
    </message>
    <message>
        <source>Open term %1</source>
        <translation>Открыть терм %1</translation>
    </message>
</context>
<context>
    <name>sema::ui::PlanSetup</name>
    <message>
        <source>(none: choose by hand)</source>
        <translation>(нет: выбрать вручную)</translation>
    </message>
    <message>
        <source>&amp;Task:</source>
        <translation>&amp;Задача:</translation>
    </message>
    <message>
        <source>&amp;Context: check the groups, drag them (or Alt+Up, Alt+Down) into order; later groups override earlier ones</source>
        <translation>&amp;Контекст: отметьте группы и расставьте их по порядку перетаскиванием (или Alt+Up, Alt+Down); следующие группы переопределяют предыдущие</translation>
    </message>
    <message>
        <source>&amp;Goal:</source>
        <translation>&amp;Цель:</translation>
    </message>
    <message>
        <source>Remove the selected goal fact (Delete)</source>
        <translation>Удалить выбранный факт цели (Delete)</translation>
    </message>
    <message>
        <source>Add Goal</source>
        <translation>Добавить цель</translation>
    </message>
</context>
<context>
    <name>sema::ui::PredicateForm</name>
    <message>
        <source>No slots yet: add the first one below.</source>
        <translation>Слотов пока нет: добавьте первый ниже.</translation>
    </message>
    <message>
        <source>Add Slot</source>
        <translation>Добавить слот</translation>
    </message>
    <message>
        <source>What the predicate says (up to 255 characters)</source>
        <translation>Что утверждает предикат (до 255 символов)</translation>
    </message>
    <message>
        <source>Add a slot: type a type-term</source>
        <translation>Новый слот: введите терм-тип</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Имя:</translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation>&amp;Описание:</translation>
    </message>
    <message>
        <source>&amp;Type:</source>
        <translation>&amp;Тип:</translation>
    </message>
    <message>
        <source>Used by:</source>
        <translation>Используется:</translation>
    </message>
    <message>
        <source>Slots (each holds a type-term)</source>
        <translation>Слоты (в каждом — терм-тип)</translation>
    </message>
    <message>
        <source>A prop&apos;s term in slot N must be the slot&apos;s type-term or a term below it.</source>
        <translation>Терм высказывания в слоте N должен быть термом-типом этого слота или термом ниже него.</translation>
    </message>
    <message>
        <source>Move this slot up</source>
        <translation>Переместить слот выше</translation>
    </message>
    <message>
        <source>Move this slot down</source>
        <translation>Переместить слот ниже</translation>
    </message>
    <message>
        <source>Remove this slot</source>
        <translation>Удалить этот слот</translation>
    </message>
    <message>
        <source>Unknown type %1</source>
        <translation>Неизвестный тип %1</translation>
    </message>
    <message>
        <source>Its props are classification edges: slot 1 is a subclass of slot 2.</source>
        <translation>Его высказывания — связи классификации: слот 1 — подкласс слота 2.</translation>
    </message>
    <message>
        <source>Slot %1: a type-term</source>
        <translation>Слот %1: терм-тип</translation>
    </message>
    <message>
        <source>no props yet: any change is allowed</source>
        <translation>высказываний пока нет: допустимо любое изменение</translation>
    </message>
    <message numerus="yes">
        <source>%n prop(s): a change must keep them fitting</source>
        <translation>
            <numerusform>в %n высказывании; изменение не должно его нарушить</numerusform>
            <numerusform>в %n высказываниях; изменение не должно их нарушить</numerusform>
            <numerusform>в %n высказываниях; изменение не должно их нарушить</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::ProblemsModel</name>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>Fix: %1</source>
        <translation>Исправление: %1</translation>
    </message>
    <message>
        <source>Element: %1</source>
        <translation>Элемент: %1</translation>
    </message>
    <message>
        <source>Check: %1</source>
        <translation>Проверка: %1</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Проблема</translation>
    </message>
    <message>
        <source>Element</source>
        <translation>Элемент</translation>
    </message>
    <message>
        <source>Fix</source>
        <translation>Исправление</translation>
    </message>
    <message>
        <source>Model</source>
        <comment>the whole model, as where a problem is</comment>
        <translation>Модель</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Терм</translation>
    </message>
    <message>
        <source>Predicate</source>
        <translation>Предикат</translation>
    </message>
    <message>
        <source>Prop</source>
        <translation>Высказывание</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>Группа</translation>
    </message>
    <message>
        <source>Rule</source>
        <translation>Правило</translation>
    </message>
    <message>
        <source>Script</source>
        <translation>Сценарий</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>#%1 (missing)</source>
        <comment>a prop or fact the model does not have: its ID</comment>
        <translation>№%1 (нет в модели)</translation>
    </message>
    <message>
        <source>Prop %1</source>
        <comment>a prop and its text: Prop ЭТО(Шкаф, Мебель)</comment>
        <translation>Высказывание %1</translation>
    </message>
    <message>
        <source>%1 #%2</source>
        <comment>an element without a name: its kind and ID, Group #12</comment>
        <translation>%1 №%2</translation>
    </message>
    <message>
        <source>%1 «%2»</source>
        <comment>an element: its kind and name, Term «Шкаф»</comment>
        <translation>%1 «%2»</translation>
    </message>
    <message>
        <source>name</source>
        <comment>the part of an element a problem is in</comment>
        <translation>имя</translation>
    </message>
    <message>
        <source>description</source>
        <comment>the part of an element a problem is in</comment>
        <translation>описание</translation>
    </message>
    <message>
        <source>type</source>
        <comment>the part of a predicate or rule a problem is in</comment>
        <translation>тип</translation>
    </message>
    <message>
        <source>number of slots</source>
        <translation>число слотов</translation>
    </message>
    <message>
        <source>number of parameters</source>
        <translation>число параметров</translation>
    </message>
    <message>
        <source>number of steps</source>
        <translation>число шагов</translation>
    </message>
    <message>
        <source>superclasses</source>
        <comment>the part of a term a problem is in</comment>
        <translation>надклассы</translation>
    </message>
    <message>
        <source>slot %1</source>
        <translation>слот %1</translation>
    </message>
    <message>
        <source>prop %1</source>
        <comment>a prop in a group: prop ЭТО(Шкаф, Мебель)</comment>
        <translation>высказывание %1</translation>
    </message>
    <message>
        <source>parameter %1 (%2)</source>
        <comment>a rule&apos;s parameter: its number and variable</comment>
        <translation>параметр %1 (%2)</translation>
    </message>
    <message>
        <source>parameter %1</source>
        <comment>a rule&apos;s parameter: its number</comment>
        <translation>параметр %1</translation>
    </message>
    <message>
        <source>precondition %1</source>
        <comment>a rule&apos;s statement: its section and number</comment>
        <translation>предусловие %1</translation>
    </message>
    <message>
        <source>effect+ %1</source>
        <comment>a rule&apos;s statement: its section and number</comment>
        <translation>эффект+ %1</translation>
    </message>
    <message>
        <source>effect− %1</source>
        <comment>a rule&apos;s statement: its section and number</comment>
        <translation>эффект− %1</translation>
    </message>
    <message>
        <source>threshold</source>
        <comment>the part of a rule a problem is in</comment>
        <translation>порог</translation>
    </message>
    <message>
        <source>probability</source>
        <comment>the part of a rule a problem is in</comment>
        <translation>вероятность</translation>
    </message>
    <message>
        <source>step %1</source>
        <comment>a script&apos;s step: its number</comment>
        <translation>шаг %1</translation>
    </message>
    <message>
        <source>precondition, fact %1</source>
        <comment>a fact of a script&apos;s precondition</comment>
        <translation>предусловие, факт %1</translation>
    </message>
    <message>
        <source>step %1, fact %2</source>
        <comment>a fact checked after a script&apos;s step</comment>
        <translation>шаг %1, факт %2</translation>
    </message>
    <message>
        <source>context %1</source>
        <comment>the Nth group of a task&apos;s context</comment>
        <translation>контекст %1</translation>
    </message>
    <message>
        <source>goal %1</source>
        <comment>a task&apos;s Nth goal</comment>
        <translation>цель %1</translation>
    </message>
    <message>
        <source>duplicate key</source>
        <comment>rows of a table with the same key</comment>
        <translation>повтор ключа</translation>
    </message>
</context>
<context>
    <name>sema::ui::ProblemsWidget</name>
    <message>
        <source>The check was cancelled.</source>
        <translation>Проверка отменена.</translation>
    </message>
    <message>
        <source>The model could not be checked: %1</source>
        <translation>Не удалось проверить модель: %1</translation>
    </message>
    <message>
        <source>Errors (%1)</source>
        <translation>Ошибки (%1)</translation>
    </message>
    <message>
        <source>Warnings (%1)</source>
        <translation>Предупреждения (%1)</translation>
    </message>
    <message>
        <source>Show errors</source>
        <translation>Показывать ошибки</translation>
    </message>
    <message>
        <source>Show warnings</source>
        <translation>Показывать предупреждения</translation>
    </message>
    <message>
        <source>All elements</source>
        <translation>Все элементы</translation>
    </message>
    <message>
        <source>Terms</source>
        <translation>Термы</translation>
    </message>
    <message>
        <source>Predicates</source>
        <translation>Предикаты</translation>
    </message>
    <message>
        <source>Props</source>
        <translation>Высказывания</translation>
    </message>
    <message>
        <source>Groups</source>
        <translation>Группы</translation>
    </message>
    <message>
        <source>Rules</source>
        <translation>Правила</translation>
    </message>
    <message>
        <source>Scripts</source>
        <translation>Сценарии</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>Задачи</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Модель</translation>
    </message>
    <message>
        <source>Filter problems</source>
        <translation>Фильтр проблем</translation>
    </message>
    <message>
        <source>Checking… %p%</source>
        <translation>Проверка… %p%</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
</context>
<context>
    <name>sema::ui::RangeSpinBox</name>
    <message>
        <source>%1 is out of range: type a number from %2 to %3. It stays %4.</source>
        <translation>%1 — вне допустимого диапазона: введите число от %2 до %3. Остаётся %4.</translation>
    </message>
</context>
<context>
    <name>sema::ui::RuleForm</name>
    <message>
        <source>Add a parameter</source>
        <translation>Добавить параметр</translation>
    </message>
    <message>
        <source>Remove the selected parameter</source>
        <translation>Удалить выбранный параметр</translation>
    </message>
    <message>
        <source>Move the parameter up (plan steps give terms in this order)</source>
        <translation>Переместить параметр выше (шаги плана задают термы в этом порядке)</translation>
    </message>
    <message>
        <source>Move the parameter down (plan steps give terms in this order)</source>
        <translation>Переместить параметр ниже (шаги плана задают термы в этом порядке)</translation>
    </message>
    <message>
        <source>What the rule does (up to 255 characters)</source>
        <translation>Что делает правило (до 255 символов)</translation>
    </message>
    <message>
        <source>Logic</source>
        <translation>Логика</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Действие</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Событие</translation>
    </message>
    <message>
        <source>Derives facts from facts (Логика)</source>
        <translation>Выводит факты из фактов (Логика)</translation>
    </message>
    <message>
        <source>What the robot can do: a plan step (Действие)</source>
        <translation>Что может сделать робот: шаг плана (Действие)</translation>
    </message>
    <message>
        <source>What happens in the world, with a probability (Событие)</source>
        <translation>Что происходит в среде с некоторой вероятностью (Событие)</translation>
    </message>
    <message>
        <source>default (%1)</source>
        <translation>по умолчанию (%1)</translation>
    </message>
    <message>
        <source>The least validity a precondition&apos;s facts need (0..100)</source>
        <translation>Наименьшая достоверность, которая нужна фактам предусловия (0..100)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>нет</translation>
    </message>
    <message>
        <source>How likely the event is to happen (0..100)</source>
        <translation>Насколько вероятно, что событие произойдёт (0..100)</translation>
    </message>
    <message>
        <source>&amp;Type:</source>
        <translation>&amp;Тип:</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Имя:</translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation>&amp;Описание:</translation>
    </message>
    <message>
        <source>&amp;Probability:</source>
        <translation>Веро&amp;ятность:</translation>
    </message>
    <message>
        <source>T&amp;hreshold:</source>
        <translation>Поро&amp;г:</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Параметры</translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation>Предусловие</translation>
    </message>
    <message>
        <source>Effect+</source>
        <translation>Эффект+</translation>
    </message>
    <message>
        <source>Effect−</source>
        <translation>Эффект−</translation>
    </message>
    <message>
        <source>only Event rules use one</source>
        <translation>нужна только событиям</translation>
    </message>
    <message>
        <source>for Event rules</source>
        <translation>для правил типа Событие</translation>
    </message>
    <message>
        <source>needed to simulate the event</source>
        <translation>нужна для симуляции события</translation>
    </message>
    <message>
        <source>Parameters (%1)</source>
        <translation>Параметры (%1)</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Rename rule %1 to %2</source>
        <translation>Переименовать правило %1 в %2</translation>
    </message>
    <message>
        <source>Describe rule %1</source>
        <translation>Изменить описание правила %1</translation>
    </message>
    <message>
        <source>Make rule %1 of type %2</source>
        <translation>Изменить тип правила %1 на %2</translation>
    </message>
    <message>
        <source>Set the threshold of rule %1 to %2</source>
        <translation>Задать порог правила %1: %2</translation>
    </message>
    <message>
        <source>Reset the threshold of rule %1 to the default (%2)</source>
        <translation>Вернуть порог правила %1 к значению по умолчанию (%2)</translation>
    </message>
    <message>
        <source>Set the probability of rule %1 to %2</source>
        <translation>Задать вероятность правила %1: %2</translation>
    </message>
    <message>
        <source>Remove the probability of rule %1</source>
        <translation>Убрать вероятность правила %1</translation>
    </message>
    <message>
        <source>Add parameter %1 to rule %2 and use it in %3</source>
        <translation>Добавить параметр %1 в правило %2 и использовать его в разделе %3</translation>
    </message>
    <message>
        <source>Add a statement to %1 of rule %2</source>
        <translation>Добавить утверждение в раздел %1 правила %2</translation>
    </message>
    <message>
        <source>Remove a statement from %1 of rule %2</source>
        <translation>Удалить утверждение из раздела %1 правила %2</translation>
    </message>
    <message>
        <source>Move a statement in %1 of rule %2</source>
        <translation>Переместить утверждение в разделе %1 правила %2</translation>
    </message>
    <message>
        <source>Change a statement in %1 of rule %2</source>
        <translation>Изменить утверждение в разделе %1 правила %2</translation>
    </message>
    <message>
        <source>Variable</source>
        <translation>Переменная</translation>
    </message>
    <message>
        <source>Type or constant</source>
        <translation>Тип или константа</translation>
    </message>
    <message>
        <source>Uses</source>
        <translation>Использований</translation>
    </message>
    <message>
        <source>VarNo: the order plan steps give terms in</source>
        <translation>VarNo: порядок, в котором шаги плана задают термы</translation>
    </message>
    <message>
        <source>fixed constant</source>
        <translation>константа без замены</translation>
    </message>
    <message>
        <source>The variable, such as ?x; empty for a fixed constant</source>
        <translation>Переменная, например ?x; пусто — константа без замены</translation>
    </message>
    <message>
        <source>a constant term</source>
        <translation>терм-константа</translation>
    </message>
    <message>
        <source>The fixed constant this parameter always is</source>
        <translation>Константа, которой всегда равен этот параметр</translation>
    </message>
    <message>
        <source>a type</source>
        <translation>тип</translation>
    </message>
    <message>
        <source>The type of %1: it binds to this term or any below it; statements use %1 with this type</source>
        <translation>Тип %1: при означивании %1 заменяется этим термом или любым термом ниже него; утверждения используют %1 с этим типом</translation>
    </message>
    <message>
        <source>unused</source>
        <translation>не используется</translation>
    </message>
    <message numerus="yes">
        <source>Used by %n statement(s)</source>
        <translation>
            <numerusform>Используется в %n утверждении</numerusform>
            <numerusform>Используется в %n утверждениях</numerusform>
            <numerusform>Используется в %n утверждениях</numerusform>
        </translation>
    </message>
    <message>
        <source>Add parameter %1 to rule %2</source>
        <translation>Добавить параметр %1 в правило %2</translation>
    </message>
    <message numerus="yes">
        <source>%1 is used by %n statement(s): change them before removing the parameter.</source>
        <translation>
            <numerusform>%1 используется в %n утверждении: измените его, прежде чем удалять параметр.</numerusform>
            <numerusform>%1 используется в %n утверждениях: измените их, прежде чем удалять параметр.</numerusform>
            <numerusform>%1 используется в %n утверждениях: измените их, прежде чем удалять параметр.</numerusform>
        </translation>
    </message>
    <message>
        <source>Remove parameter %1 of rule %2</source>
        <translation>Удалить параметр %1 правила %2</translation>
    </message>
    <message>
        <source>Move parameter %1 of rule %2</source>
        <translation>Переместить параметр %1 правила %2</translation>
    </message>
    <message numerus="yes">
        <source>%1 is used by %n statement(s): change them before making the parameter a fixed constant.</source>
        <translation>
            <numerusform>%1 используется в %n утверждении: измените его, прежде чем делать параметр константой без замены.</numerusform>
            <numerusform>%1 используется в %n утверждениях: измените их, прежде чем делать параметр константой без замены.</numerusform>
            <numerusform>%1 используется в %n утверждениях: измените их, прежде чем делать параметр константой без замены.</numerusform>
        </translation>
    </message>
    <message>
        <source>Make parameter %1 of rule %2 the fixed constant %3</source>
        <translation>Сделать параметр %1 правила %2 константой %3 без замены</translation>
    </message>
    <message>
        <source>“%1” is not a variable name: ? and a name without blanks, parentheses, commas or colons.</source>
        <translation>«%1» — не имя переменной: нужны знак ? и имя без пробелов, скобок, запятых и двоеточий.</translation>
    </message>
    <message>
        <source>Make parameter %1 of rule %2 the variable %3</source>
        <translation>Сделать параметр %1 правила %2 переменной %3</translation>
    </message>
    <message>
        <source>Rename variable %1 of rule %2 to %3</source>
        <translation>Переименовать переменную %1 правила %2 в %3</translation>
    </message>
    <message>
        <source>Make the fixed constant of rule %1 %2</source>
        <translation>Заменить константу правила %1 на %2</translation>
    </message>
    <message>
        <source>Make %1 of rule %2 a %3</source>
        <translation>Задать для %1 правила %2 тип %3</translation>
    </message>
</context>
<context>
    <name>sema::ui::ScriptForm</name>
    <message>
        <source>Add Step</source>
        <translation>Добавить шаг</translation>
    </message>
    <message>
        <source>What the plan achieves (up to 255 characters)</source>
        <translation>Чего достигает план (до 255 символов)</translation>
    </message>
    <message>
        <source>No precondition: the plan may start anywhere.</source>
        <translation>Предусловия нет: план можно начать в любой ситуации.</translation>
    </message>
    <message>
        <source>Add a step: an Action rule or a plan</source>
        <translation>Новый шаг: правило типа Действие или план</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Имя:</translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation>&amp;Описание:</translation>
    </message>
    <message>
        <source>Precondition (step 0)</source>
        <translation>Предусловие (шаг 0)</translation>
    </message>
    <message>
        <source>A new step binds each parameter to its type: choose the terms it acts on.</source>
        <translation>Новый шаг означивает каждый параметр его типом: выберите термы, над которыми он действует.</translation>
    </message>
    <message>
        <source>Choose the new step&apos;s Action rule or plan.</source>
        <translation>Выберите для нового шага правило типа Действие или план.</translation>
    </message>
    <message>
        <source>There is no Action rule or plan “%1”.</source>
        <translation>Нет правила типа Действие или плана «%1».</translation>
    </message>
</context>
<context>
    <name>sema::ui::ScriptStepWidget</name>
    <message>
        <source>Open this rule or plan</source>
        <translation>Открыть это правило или план</translation>
    </message>
    <message>
        <source>Move this step up</source>
        <translation>Переместить шаг выше</translation>
    </message>
    <message>
        <source>Move this step down</source>
        <translation>Переместить шаг ниже</translation>
    </message>
    <message>
        <source>Remove this step</source>
        <translation>Удалить этот шаг</translation>
    </message>
    <message>
        <source>A sub-plan: it runs its own steps here.</source>
        <translation>Подплан: здесь выполняются его собственные шаги.</translation>
    </message>
    <message>
        <source>Checked after the step:</source>
        <translation>Проверяется после шага:</translation>
    </message>
    <message>
        <source>An Action rule or a plan: type its name</source>
        <translation>Правило типа Действие или план: введите имя</translation>
    </message>
    <message>
        <source>What the step does: an Action rule applied to terms, or a sub-plan</source>
        <translation>Что делает шаг: правило типа Действие, применённое к термам, или подплан</translation>
    </message>
    <message>
        <source>Nothing is checked after this step.</source>
        <translation>После этого шага ничего не проверяется.</translation>
    </message>
    <message>
        <source>Action %1(%2)</source>
        <translation>Действие %1(%2)</translation>
    </message>
    <message numerus="yes">
        <source>Plan %1, %n step(s)</source>
        <translation>
            <numerusform>План %1, %n шаг</numerusform>
            <numerusform>План %1, %n шага</numerusform>
            <numerusform>План %1, %n шагов</numerusform>
        </translation>
    </message>
    <message>
        <source>There is no Action rule or plan “%1”.</source>
        <translation>Нет правила типа Действие или плана «%1».</translation>
    </message>
    <message>
        <source>Step %1</source>
        <translation>Шаг %1</translation>
    </message>
    <message>
        <source>(a rule or plan that no longer exists)</source>
        <translation>(правило или план, которого больше нет)</translation>
    </message>
    <message>
        <source>fixed constant</source>
        <translation>константа без замены</translation>
    </message>
    <message>
        <source>A fixed constant parameter of the rule: always %1</source>
        <translation>Параметр правила — константа без замены: всегда %1</translation>
    </message>
    <message>
        <source>%1: %2 or a term below it</source>
        <translation>%1: %2 или терм ниже него</translation>
    </message>
</context>
<context>
    <name>sema::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>Настройки</translation>
    </message>
    <message>
        <source>Written to RecUser of every row you change</source>
        <translation>Записывается в RecUser каждой изменённой вами строки</translation>
    </message>
    <message>
        <source>The system&apos;s language</source>
        <translation>Язык системы</translation>
    </message>
    <message>
        <source>&amp;Your name:</source>
        <translation>&amp;Ваше имя:</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Язык:</translation>
    </message>
    <message>
        <source>A new language is used from the next start of Sema.</source>
        <translation>Новый язык начнёт действовать при следующем запуске Sema.</translation>
    </message>
</context>
<context>
    <name>sema::ui::SimTimeline</name>
    <message>
        <source>Step</source>
        <translation>Шаг</translation>
    </message>
    <message>
        <source>Plan %1</source>
        <translation>План %1</translation>
    </message>
    <message>
        <source>Run a simulation to see it along time</source>
        <translation>Запустите симуляцию, чтобы увидеть её на шкале времени</translation>
    </message>
    <message>
        <source>start</source>
        <translation>начало</translation>
    </message>
    <message>
        <source>Plan %1: %2</source>
        <translation>План %1: %2</translation>
    </message>
</context>
<context>
    <name>sema::ui::SimulationView</name>
    <message>
        <source>There is no run to export</source>
        <translation>Нет прогона для экспорта</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>Не удалось записать %1: %2</translation>
    </message>
    <message>
        <source>Export Trace</source>
        <translation>Экспорт трассы</translation>
    </message>
    <message>
        <source>JSON files (*.json);;All files (*)</source>
        <translation>Файлы JSON (*.json);;Все файлы (*)</translation>
    </message>
    <message>
        <source>Choose a goal to simulate.</source>
        <translation>Выберите цель для симуляции.</translation>
    </message>
    <message>
        <source>Simulating…</source>
        <translation>Симуляция…</translation>
    </message>
    <message>
        <source>Run simulates the plan from the seed; then step through it.</source>
        <translation>«Запустить» выполняет симуляцию плана с заданным зерном; затем пройдите прогон по шагам.</translation>
    </message>
    <message>
        <source>start</source>
        <translation>начало</translation>
    </message>
    <message>
        <source>Seed %1 · %2 (%3 of %4)</source>
        <translation>Зерно %1 · %2 (%3 из %4)</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Запустить</translation>
    </message>
    <message>
        <source>Simulate the whole run from the seed, then show it from its start</source>
        <translation>Смоделировать весь прогон с заданным зерном и показать его с начала</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Шаг</translation>
    </message>
    <message>
        <source>Show the next moment of the run</source>
        <translation>Показать следующий момент прогона</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>Продолжить</translation>
    </message>
    <message>
        <source>Go on to the next event, reflex, fault, failure, replan or the end</source>
        <translation>Перейти к следующему событию, рефлексу, сбою, отказу, перепланированию или к концу</translation>
    </message>
    <message>
        <source>Run to End</source>
        <translation>До конца</translation>
    </message>
    <message>
        <source>Show the whole run</source>
        <translation>Показать весь прогон</translation>
    </message>
    <message>
        <source>Restart</source>
        <translation>В начало</translation>
    </message>
    <message>
        <source>Back to the start of the run</source>
        <translation>Вернуться к началу прогона</translation>
    </message>
    <message>
        <source>Export Trace…</source>
        <translation>Экспорт трассы…</translation>
    </message>
    <message>
        <source>Save the run&apos;s trace as JSON</source>
        <translation>Сохранить трассу прогона в JSON</translation>
    </message>
    <message>
        <source>Copy Trace</source>
        <translation>Копировать трассу</translation>
    </message>
    <message>
        <source>Copy the run&apos;s trace as text</source>
        <translation>Скопировать трассу прогона как текст</translation>
    </message>
    <message>
        <source>&amp;Seed:</source>
        <translation>&amp;Зерно:</translation>
    </message>
    <message>
        <source>The seed decides which assumptions hold and which events fire: the same seed gives the same run</source>
        <translation>Зерно определяет, какие предположения истинны и какие события происходят: одно и то же зерно даёт один и тот же прогон</translation>
    </message>
    <message>
        <source>Max &amp;replans:</source>
        <translation>Макс. &amp;перепланирований:</translation>
    </message>
    <message>
        <source>How often the Monitor may replan before it gives up</source>
        <translation>Сколько раз Монитор может перепланировать, прежде чем сдаться</translation>
    </message>
    <message>
        <source>Scripts &amp;first</source>
        <translation>Сначала &amp;сценарии</translation>
    </message>
    <message>
        <source>Look for a Script of the model whose steps reach the goal before asking the planner</source>
        <translation>Искать сценарий модели, шаги которого достигают цели, прежде чем обращаться к Планировщику</translation>
    </message>
    <message>
        <source>Filter facts</source>
        <translation>Фильтр фактов</translation>
    </message>
    <message>
        <source>Only changes and doubts</source>
        <translation>Только изменения и сомнения</translation>
    </message>
    <message>
        <source>Show only the facts changed at this moment and those the Monitor is unsure or wrong about</source>
        <translation>Показывать только факты, изменившиеся в этот момент, и те, в которых Монитор не уверен или ошибается</translation>
    </message>
    <message>
        <source>Monte Carlo</source>
        <translation>Монте-Карло</translation>
    </message>
    <message>
        <source>R&amp;uns:</source>
        <translation>Про&amp;гонов:</translation>
    </message>
    <message>
        <source>How many runs, with the seeds from the seed on</source>
        <translation>Сколько прогонов; зёрна идут подряд, начиная с заданного</translation>
    </message>
    <message>
        <source>Run Monte Carlo</source>
        <translation>Запустить Монте-Карло</translation>
    </message>
    <message>
        <source>Simulate the plan from many seeds: how often it reaches the goal, and which facts make it fail</source>
        <translation>Смоделировать план со многими зёрнами: как часто он достигает цели и какие факты приводят к отказу</translation>
    </message>
    <message>
        <source>Simulating… %p%</source>
        <translation>Симуляция… %p%</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <source>Copy Report</source>
        <translation>Копировать отчёт</translation>
    </message>
    <message>
        <source>Copy the Monte Carlo&apos;s report as text</source>
        <translation>Скопировать отчёт Монте-Карло как текст</translation>
    </message>
    <message>
        <source>The simulation could not run: %1</source>
        <translation>Не удалось выполнить симуляцию: %1</translation>
    </message>
    <message>
        <source>The Monte Carlo could not run: %1</source>
        <translation>Не удалось выполнить Монте-Карло: %1</translation>
    </message>
</context>
<context>
    <name>sema::ui::StateExplorer</name>
    <message>
        <source>Logic</source>
        <translation>Логика</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Действие</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Событие</translation>
    </message>
    <message>
        <source>Open a model and choose a context to explore its states.</source>
        <translation>Откройте модель и выберите контекст, чтобы исследовать его состояния.</translation>
    </message>
    <message>
        <source>derived</source>
        <translation>выведен</translation>
    </message>
    <message>
        <source>made false</source>
        <translation>стал ложным</translation>
    </message>
    <message>
        <source>no change</source>
        <translation>ничего не меняет</translation>
    </message>
    <message>
        <source>probability %1%</source>
        <translation>вероятность %1%</translation>
    </message>
    <message numerus="yes">
        <source>%n fact(s) hold, %1 of them derived; %2 binding(s) apply.</source>
        <translation>
            <numerusform>Истинен %n факт, из них выведенных: %1; применимых означиваний: %2.</numerusform>
            <numerusform>Истинны %n факта, из них выведенных: %1; применимых означиваний: %2.</numerusform>
            <numerusform>Истинно %n фактов, из них выведенных: %1; применимых означиваний: %2.</numerusform>
        </translation>
    </message>
    <message>
        <source>Hidden: %1 fact(s) (the map, or the filter), %2 binding(s) that change nothing.</source>
        <translation>Скрыто фактов: %1 (карта или фильтр); означиваний, которые ничего не меняют: %2.</translation>
    </message>
    <message numerus="yes">
        <source>After %n step(s) applied by hand: what they changed is highlighted.</source>
        <translation>
            <numerusform>После %n шага, применённого вручную: изменения выделены.</numerusform>
            <numerusform>После %n шагов, применённых вручную: изменения выделены.</numerusform>
            <numerusform>После %n шагов, применённых вручную: изменения выделены.</numerusform>
        </translation>
    </message>
    <message>
        <source>Fact</source>
        <translation>Факт</translation>
    </message>
    <message>
        <source>Validity</source>
        <translation>Достоверность</translation>
    </message>
    <message>
        <source>How</source>
        <translation>Как</translation>
    </message>
    <message>
        <source>Binding</source>
        <translation>Означивание</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Примечание</translation>
    </message>
    <message>
        <source>Applicable bindings (double-click or Enter applies one)</source>
        <translation>Применимые означивания (двойной щелчок или Enter применяет)</translation>
    </message>
    <message>
        <source>Applied so far</source>
        <translation>Уже применено</translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation>&amp;Применить</translation>
    </message>
    <message>
        <source>Apply the selected binding: step the state forward</source>
        <translation>Применить выбранное означивание: продвинуть состояние на шаг</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>&amp;Назад</translation>
    </message>
    <message>
        <source>Undo the last binding applied here (Alt+Backspace)</source>
        <translation>Отменить последнее применённое здесь означивание (Alt+Backspace)</translation>
    </message>
    <message>
        <source>&amp;Next Plan Step</source>
        <translation>&amp;Следующий шаг плана</translation>
    </message>
    <message>
        <source>Apply the plan&apos;s next step (F11)</source>
        <translation>Применить следующий шаг плана (F11)</translation>
    </message>
    <message>
        <source>&amp;Reset</source>
        <translation>Сбр&amp;осить</translation>
    </message>
    <message>
        <source>Start again from the context&apos;s state</source>
        <translation>Начать заново с состояния контекста</translation>
    </message>
    <message>
        <source>Filter facts and bindings</source>
        <translation>Фильтр фактов и означиваний</translation>
    </message>
    <message>
        <source>Show the &amp;map</source>
        <translation>Показывать &amp;карту</translation>
    </message>
    <message>
        <source>Also show the certain facts that nothing changes (walls, doors&apos; places, classification)</source>
        <translation>Показывать также несомненные факты, которые ничто не меняет (стены, расположение дверей, классификация)</translation>
    </message>
    <message>
        <source>State (double-click a fact to open it)</source>
        <translation>Состояние (двойной щелчок по факту открывает его)</translation>
    </message>
    <message>
        <source>Show bindings that change no&amp;thing</source>
        <translation>Показывать означивания, которые ничего не &amp;меняют</translation>
    </message>
</context>
<context>
    <name>sema::ui::StatementList</name>
    <message>
        <source>Remove the selected statement (Del)</source>
        <translation>Удалить выбранное утверждение (Del)</translation>
    </message>
    <message>
        <source>Move the statement up</source>
        <translation>Переместить утверждение выше</translation>
    </message>
    <message>
        <source>Move the statement down</source>
        <translation>Переместить утверждение ниже</translation>
    </message>
    <message>
        <source>&amp;Predicate:</source>
        <translation>Пре&amp;дикат:</translation>
    </message>
    <message>
        <source>?x or constant</source>
        <translation>?x или константа</translation>
    </message>
    <message>
        <source>A variable of a type that fits the slot, or “constant” for a fixed term; type a new ?name to add a parameter</source>
        <translation>Переменная подходящего к слоту типа или «константа» для конкретного терма; введите новое ?имя, чтобы добавить параметр</translation>
    </message>
    <message>
        <source>No statements. Add one with +.</source>
        <translation>Утверждений нет. Добавьте первое кнопкой +.</translation>
    </message>
    <message>
        <source>Select a statement to edit it.</source>
        <translation>Выберите утверждение, чтобы изменить его.</translation>
    </message>
    <message>
        <source>any term</source>
        <translation>любой терм</translation>
    </message>
    <message>
        <source>%1. %2</source>
        <translation>%1. %2</translation>
    </message>
    <message>
        <source>Slot %1 of %2: %3 or a term below it</source>
        <translation>Слот %1 предиката %2: %3 или терм ниже него</translation>
    </message>
    <message>
        <source>Parameter %1 %2</source>
        <translation>Параметр %1 %2</translation>
    </message>
    <message>
        <source>%1 %2 is not a parameter</source>
        <translation>%1 %2 — не параметр</translation>
    </message>
    <message>
        <source>constant</source>
        <translation>константа</translation>
    </message>
    <message>
        <source>type of %1</source>
        <translation>тип %1</translation>
    </message>
    <message>
        <source>a term: %1 or below</source>
        <translation>терм: %1 или ниже</translation>
    </message>
    <message>
        <source>%1 is a parameter: change its type in Parameters</source>
        <translation>%1 — параметр: его тип меняется на вкладке «Параметры»</translation>
    </message>
    <message>
        <source>A term that fits the slot: %1 or a term below it</source>
        <translation>Терм, подходящий к слоту: %1 или терм ниже него</translation>
    </message>
    <message>
        <source>The model has no predicates yet.</source>
        <translation>В модели пока нет предикатов.</translation>
    </message>
    <message>
        <source>Type the name of a predicate.</source>
        <translation>Введите имя предиката.</translation>
    </message>
    <message>
        <source>There is no predicate “%1”.</source>
        <translation>Нет предиката «%1».</translation>
    </message>
    <message>
        <source>“%1” is not a variable name: ? and a name without blanks, parentheses, commas or colons.</source>
        <translation>«%1» — не имя переменной: нужны знак ? и имя без пробелов, скобок, запятых и двоеточий.</translation>
    </message>
    <message>
        <source>Choose a variable such as ?x, or “constant” and a term.</source>
        <translation>Выберите переменную, например ?x, или «константа» и терм.</translation>
    </message>
    <message>
        <source>Add a statement after the selected one: choose its predicate</source>
        <translation>Добавить утверждение после выбранного: выберите его предикат</translation>
    </message>
    <message>
        <source>Predicate: type its name</source>
        <translation>Предикат: введите его имя</translation>
    </message>
    <message>
        <source>The new statement&apos;s predicate: Enter adds the statement, Esc gives up</source>
        <translation>Предикат нового утверждения: Enter добавляет утверждение, Esc отменяет</translation>
    </message>
    <message>
        <source>&amp;New statement:</source>
        <translation>&amp;Новое утверждение:</translation>
    </message>
</context>
<context>
    <name>sema::ui::SummaryView</name>
    <message>
        <source>Open Model…</source>
        <translation>Открыть модель…</translation>
    </message>
    <message>
        <source>No model open</source>
        <translation>Модель не открыта</translation>
    </message>
    <message>
        <source>Sema shows the semantic model of the RB-2 service robot.</source>
        <translation>Sema показывает семантическую модель сервисного робота РБ-2.</translation>
    </message>
    <message>
        <source>Open a model file (File ▸ Open…, Ctrl+O), pick one from File ▸ Recent Files, or drop a .db file onto this window.</source>
        <translation>Откройте файл модели (Файл ▸ Открыть…, Ctrl+O), выберите его в меню Файл ▸ Недавние файлы или перетащите файл .db в это окно.</translation>
    </message>
    <message>
        <source>Terms</source>
        <translation>Термы</translation>
    </message>
    <message>
        <source>%1 type-terms, %2 constant-terms</source>
        <translation>типов: %1, констант: %2</translation>
    </message>
    <message>
        <source>Classification pairs</source>
        <translation>Пары классификации</translation>
    </message>
    <message>
        <source>TermTypes: ancestor and descendant</source>
        <translation>TermTypes: предок и потомок</translation>
    </message>
    <message>
        <source>Predicates</source>
        <translation>Предикаты</translation>
    </message>
    <message>
        <source>Props</source>
        <translation>Высказывания</translation>
    </message>
    <message>
        <source>%1 slot rows</source>
        <translation>строк слотов: %1</translation>
    </message>
    <message>
        <source>Groups</source>
        <translation>Группы</translation>
    </message>
    <message>
        <source>%1 props with a validity</source>
        <translation>высказываний с достоверностью: %1</translation>
    </message>
    <message>
        <source>Rules</source>
        <translation>Правила</translation>
    </message>
    <message>
        <source>%1 logic, %2 action, %3 event</source>
        <translation>логика: %1, действия: %2, события: %3</translation>
    </message>
    <message>
        <source>Scripts</source>
        <translation>Сценарии</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>Задачи</translation>
    </message>
    <message>
        <source>Deleted terms</source>
        <translation>Удалённые термы</translation>
    </message>
    <message>
        <source>kept for the history</source>
        <translation>хранятся для истории</translation>
    </message>
    <message>
        <source>Schema: %1. Read-only: %2</source>
        <translation>Схема: %1. Только чтение: %2</translation>
    </message>
    <message>
        <source>Schema: %1. Every edit is saved to the file as you make it; Undo takes it back.</source>
        <translation>Схема: %1. Каждое изменение сразу записывается в файл; его можно отменить.</translation>
    </message>
    <message>
        <source>Select an element in the navigator to edit it, or create one with Edit ▸ New.</source>
        <translation>Выберите элемент в навигаторе, чтобы изменить его, или создайте новый: Правка ▸ Создать.</translation>
    </message>
    <message>
        <source>Schema: %1, on a server the team shares. Every edit is saved there as you make it, and others&apos; edits appear here as they make them; Undo takes yours back.</source>
        <translation>Схема: %1, на общем сервере команды. Каждая правка сохраняется там сразу, правки других появляются здесь по мере их внесения; «Отменить» отменяет ваши.</translation>
    </message>
</context>
<context>
    <name>sema::ui::SvgGraphView</name>
    <message>
        <source>Could not write %1: %2</source>
        <translation>Не удалось записать %1: %2</translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation>Увеличить</translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation>Уменьшить</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Вписать</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>The graph&apos;s SVG could not be read</source>
        <translation>Не удалось прочитать SVG графа</translation>
    </message>
    <message>
        <source>There is no graph to export</source>
        <translation>Нет графа для экспорта</translation>
    </message>
    <message>
        <source>Not enough memory for a %1×%2 image</source>
        <translation>Недостаточно памяти для изображения %1×%2</translation>
    </message>
    <message>
        <source>Export Graph as PNG</source>
        <translation>Экспорт графа в PNG</translation>
    </message>
    <message>
        <source>Export Graph as SVG</source>
        <translation>Экспорт графа в SVG</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Изображения PNG (*.png)</translation>
    </message>
    <message>
        <source>SVG images (*.svg)</source>
        <translation>Изображения SVG (*.svg)</translation>
    </message>
    <message>
        <source>Export Graph</source>
        <translation>Экспорт графа</translation>
    </message>
</context>
<context>
    <name>sema::ui::TableInspector</name>
    <message>
        <source>NULL</source>
        <comment>an SQL NULL in a table cell</comment>
        <translation>NULL</translation>
    </message>
    <message numerus="yes">
        <source>BLOB, %n byte(s)</source>
        <translation>
            <numerusform>BLOB, %n байт</numerusform>
            <numerusform>BLOB, %n байта</numerusform>
            <numerusform>BLOB, %n байт</numerusform>
        </translation>
    </message>
    <message>
        <source>NULL: no value (unlike an empty text)</source>
        <translation>NULL: значения нет (в отличие от пустого текста)</translation>
    </message>
    <message>
        <source>&amp;Table:</source>
        <translation>Табли&amp;ца:</translation>
    </message>
    <message>
        <source>C&amp;olumn:</source>
        <translation>Стол&amp;бец:</translation>
    </message>
    <message>
        <source>The tables of the file with their row counts: the robot&apos;s tables first, then any others</source>
        <translation>Таблицы файла с числом строк: сначала таблицы робота, затем остальные</translation>
    </message>
    <message>
        <source>Filter: contains, any case; =value for an exact match</source>
        <translation>Фильтр: подстрока без учёта регистра; =значение — точное совпадение</translation>
    </message>
    <message>
        <source>Shows the rows whose chosen column (or any column) contains the text, ignoring case. Start with = to match a whole value, e.g. =12 for an ID. NULL has no text and never matches. (Ctrl+F)</source>
        <translation>Показывает строки, в которых выбранный столбец (или любой столбец) содержит текст, без учёта регистра. Начните с =, чтобы искать значение целиком, например =12 для ID. У NULL нет текста, он никогда не совпадает. (Ctrl+F)</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Обновить</translation>
    </message>
    <message>
        <source>Read the tables again</source>
        <translation>Заново прочитать таблицы</translation>
    </message>
    <message>
        <source>All columns</source>
        <translation>Все столбцы</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>Не удалось прочитать %1: %2</translation>
    </message>
    <message>
        <source>No model is open.</source>
        <translation>Модель не открыта.</translation>
    </message>
    <message>
        <source>The file has no tables.</source>
        <translation>В файле нет таблиц.</translation>
    </message>
    <message numerus="yes">
        <source>%Ln row(s)</source>
        <translation>
            <numerusform>%Ln строка</numerusform>
            <numerusform>%Ln строки</numerusform>
            <numerusform>%Ln строк</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln row(s) of %1</source>
        <translation>
            <numerusform>%Ln строка из %1</numerusform>
            <numerusform>%Ln строки из %1</numerusform>
            <numerusform>%Ln строк из %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::TaskForm</name>
    <message>
        <source>Add</source>
        <translation>Добавить</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Выше</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Ниже</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Удалить</translation>
    </message>
    <message>
        <source>The plan may have at most this many steps</source>
        <translation>Наибольшее допустимое число шагов плана</translation>
    </message>
    <message>
        <source>The plan&apos;s validity (the least validity it relies on) must be at least this</source>
        <translation>Достоверность плана (наименьшая из достоверностей, на которые он опирается) должна быть не ниже этой</translation>
    </message>
    <message>
        <source>At least this percentage of simulated runs must reach the goal</source>
        <translation>Наименьшая доля прогонов симуляции (в процентах), которые должны достичь цели</translation>
    </message>
    <message>
        <source>How many runs the simulation makes</source>
        <translation>Сколько прогонов делает симуляция</translation>
    </message>
    <message>
        <source>What the task checks (up to 255 characters)</source>
        <translation>Что проверяет задача (до 255 символов)</translation>
    </message>
    <message>
        <source>Add a group: type its name</source>
        <translation>Добавить группу: введите имя</translation>
    </message>
    <message>
        <source>No goal yet: add the facts the plan must make true.</source>
        <translation>Цели пока нет: добавьте факты, которые план должен сделать истинными.</translation>
    </message>
    <message>
        <source>Add Goal</source>
        <translation>Добавить цель</translation>
    </message>
    <message>
        <source>a plan is found</source>
        <translation>план найден</translation>
    </message>
    <message>
        <source>no plan exists</source>
        <translation>плана не существует</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Имя:</translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation>&amp;Описание:</translation>
    </message>
    <message>
        <source>Context (later groups override earlier ones)</source>
        <translation>Контекст (следующие группы переопределяют предыдущие)</translation>
    </message>
    <message>
        <source>Goal (facts the plan must make true)</source>
        <translation>Цель (факты, которые план должен сделать истинными)</translation>
    </message>
    <message>
        <source>Expected outcome</source>
        <translation>Ожидаемый результат</translation>
    </message>
    <message>
        <source>&amp;Expect:</source>
        <translation>О&amp;жидается:</translation>
    </message>
    <message>
        <source>Max &amp;steps:</source>
        <translation>Макс. &amp;шагов:</translation>
    </message>
    <message>
        <source>Min &amp;validity:</source>
        <translation>Мин. &amp;достоверность:</translation>
    </message>
    <message>
        <source>Min su&amp;ccess:</source>
        <translation>Мин. доля &amp;успехов:</translation>
    </message>
    <message>
        <source>&amp;Runs:</source>
        <translation>Про&amp;гонов:</translation>
    </message>
    <message>
        <source>“none”: the task sets no limit there.</source>
        <translation>«нет»: задача не задаёт здесь ограничения.</translation>
    </message>
    <message>
        <source>Choose the group to add to the context.</source>
        <translation>Выберите группу, которую нужно добавить в контекст.</translation>
    </message>
    <message>
        <source>There is no group “%1”.</source>
        <translation>Нет группы «%1».</translation>
    </message>
    <message>
        <source>none</source>
        <translation>нет</translation>
    </message>
    <message>
        <source>%1 is already in the context.</source>
        <translation>Группа %1 уже есть в контексте.</translation>
    </message>
    <message>
        <source>%1 is already a goal.</source>
        <translation>%1 уже входит в цель.</translation>
    </message>
</context>
<context>
    <name>sema::ui::TasksWidget</name>
    <message>
        <source>running %1 of %2</source>
        <translation>выполняется %1 из %2</translation>
    </message>
    <message>
        <source>not run yet</source>
        <translation>ещё не запускалась</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 мс</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 с</translation>
    </message>
    <message>
        <source>The tasks could not be run: %1</source>
        <translation>Задачи не удалось выполнить: %1</translation>
    </message>
    <message>
        <source>The model has no tasks.</source>
        <translation>В модели нет задач.</translation>
    </message>
    <message>
        <source>Not run yet</source>
        <translation>Ещё не запускались</translation>
    </message>
    <message>
        <source>out of date: Run Tasks (%1)</source>
        <translation>устарело: выполните задачи (%1)</translation>
    </message>
    <message>
        <source>&amp;Run Tasks</source>
        <translation>&amp;Выполнить задачи</translation>
    </message>
    <message>
        <source>Run Tasks</source>
        <translation>Выполнить задачи</translation>
    </message>
    <message>
        <source>Run the model&apos;s tasks again, in the background (%1)</source>
        <translation>Заново выполнить задачи модели в фоновом режиме (%1)</translation>
    </message>
    <message>
        <source>Run every task of the model again, in the background</source>
        <translation>Заново выполнить все задачи модели в фоновом режиме</translation>
    </message>
    <message>
        <source>Run automatically after every edit</source>
        <translation>Выполнять автоматически после каждого изменения</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Результат</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Время</translation>
    </message>
</context>
<context>
    <name>sema::ui::TermForm</name>
    <message>
        <source>What the term means (up to 255 characters)</source>
        <translation>Что означает терм (до 255 символов)</translation>
    </message>
    <message>
        <source>Add a superclass…</source>
        <translation>Добавить надкласс…</translation>
    </message>
    <message>
        <source>Add a subclass…</source>
        <translation>Добавить подкласс…</translation>
    </message>
    <message>
        <source>Add the term typed on the left (Enter)</source>
        <translation>Добавить терм, введённый слева (Enter)</translation>
    </message>
    <message>
        <source>Remove the selected terms (Del)</source>
        <translation>Убрать выбранные термы (Del)</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Имя:</translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation>&amp;Описание:</translation>
    </message>
    <message>
        <source>Superclasses (это)</source>
        <translation>Надклассы (это)</translation>
    </message>
    <message>
        <source>Subclasses</source>
        <translation>Подклассы</translation>
    </message>
    <message>
        <source>Where it is used (its volume)</source>
        <translation>Где используется (объём терма)</translation>
    </message>
    <message>
        <source>In no group</source>
        <translation>Вне групп</translation>
    </message>
    <message>
        <source>In %1</source>
        <translation>В группах: %1</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… и ещё %n</numerusform>
            <numerusform>… и ещё %n</numerusform>
            <numerusform>… и ещё %n</numerusform>
        </translation>
    </message>
    <message>
        <source>No prop names this term.</source>
        <translation>Ни одно высказывание не упоминает этот терм.</translation>
    </message>
    <message numerus="yes">
        <source>Remove %n superclass(es) of %1</source>
        <translation>
            <numerusform>Убрать %n надкласс терма %1</numerusform>
            <numerusform>Убрать %n надкласса терма %1</numerusform>
            <numerusform>Убрать %n надклассов терма %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Remove %n subclass(es) of %1</source>
        <translation>
            <numerusform>Убрать %n подкласс терма %1</numerusform>
            <numerusform>Убрать %n подкласса терма %1</numerusform>
            <numerusform>Убрать %n подклассов терма %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::TermPicker</name>
    <message>
        <source>Type the name of a term.</source>
        <translation>Введите имя терма.</translation>
    </message>
    <message>
        <source>There is no term “%1”.</source>
        <translation>Нет терма «%1».</translation>
    </message>
    <message>
        <source>“%1” does not fit here: it is not %2 or below it.</source>
        <translation>«%1» здесь не подходит: это не %2 и не терм ниже него.</translation>
    </message>
    <message>
        <source>“%1” cannot be chosen here.</source>
        <translation>«%1» здесь выбрать нельзя.</translation>
    </message>
</context>
<context>
    <name>sema::ui::TermTreeModel</name>
    <message>
        <source>type-term</source>
        <translation>Терм-Тип</translation>
    </message>
    <message>
        <source>constant-term</source>
        <translation>Терм-Константа</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Терм</translation>
    </message>
</context>
<context>
    <name>sema::ui::WhyNotView</name>
    <message>
        <source>any %1</source>
        <translation>любой терм типа %1</translation>
    </message>
    <message>
        <source>%1 (constant):</source>
        <translation>%1 (константа):</translation>
    </message>
    <message>
        <source>There is no rule “%1”.</source>
        <translation>Нет правила «%1».</translation>
    </message>
    <message>
        <source>There is no term “%1”.</source>
        <translation>Нет терма «%1».</translation>
    </message>
    <message>
        <source>%1 applies here in %2 of %3 binding(s).</source>
        <translation>%1 применяется здесь при %2 из %3 означиваний.</translation>
    </message>
    <message>
        <source>%1 applies in none of its %3 binding(s) here.%2</source>
        <translation>%1 здесь не применяется ни при одном из своих означиваний (всего %3).%2</translation>
    </message>
    <message>
        <source>Threshold %1. The most promising bindings first.</source>
        <translation>Порог %1. Сначала самые перспективные означивания.</translation>
    </message>
    <message>
        <source>Only the first %1 bindings were judged.</source>
        <translation>Оценены только первые %1 означиваний.</translation>
    </message>
    <message>
        <source>%1: applies, validity %2</source>
        <translation>%1: применяется, достоверность %2</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n failure(s)</source>
        <translation>
            <numerusform>%1: %n невыполненное условие</numerusform>
            <numerusform>%1: %n невыполненных условия</numerusform>
            <numerusform>%1: %n невыполненных условий</numerusform>
        </translation>
    </message>
    <message>
        <source>Add a goal in the panel on the left first.</source>
        <translation>Сначала добавьте цель на панели слева.</translation>
    </message>
    <message>
        <source>Every goal fact can be reached in this context.</source>
        <translation>В этом контексте достижим каждый факт цели.</translation>
    </message>
    <message>
        <source>Some goal facts can never hold in this context:</source>
        <translation>Некоторые факты цели в этом контексте никогда не станут истинными:</translation>
    </message>
    <message>
        <source>&amp;Rule:</source>
        <translation>&amp;Правило:</translation>
    </message>
    <message>
        <source>The rule you expected to apply</source>
        <translation>Правило, которое, как вы ожидали, должно примениться</translation>
    </message>
    <message>
        <source>&amp;Why Not?</source>
        <translation>Почему &amp;нет?</translation>
    </message>
    <message>
        <source>Judge each binding&apos;s preconditions in the context&apos;s state</source>
        <translation>Проверить предусловия каждого означивания в состоянии контекста</translation>
    </message>
    <message>
        <source>Why No &amp;Plan?</source>
        <translation>Почему нет п&amp;лана?</translation>
    </message>
    <message>
        <source>Which goal facts can never hold in the context, and the earliest level of the others</source>
        <translation>Какие факты цели в контексте никогда не станут истинными и на каком самом раннем уровне достижимы остальные</translation>
    </message>
    <message>
        <source>Pin parameters to the terms you expected (leave a field empty for any term of its type). Double-click a line to open its rule or fact.</source>
        <translation>Закрепите параметры за ожидаемыми термами (пустое поле — любой терм его типа). Двойной щелчок по строке открывает её правило или факт.</translation>
    </message>
</context>
<context>
    <name>sema::ui::sim::StateModel</name>
    <message>
        <source>true</source>
        <translation>истинно</translation>
    </message>
    <message>
        <source>false</source>
        <translation>ложно</translation>
    </message>
    <message>
        <source>derived</source>
        <translation>выведен</translation>
    </message>
    <message>
        <source>Became true at this moment.</source>
        <translation>Стал истинным в этот момент.</translation>
    </message>
    <message>
        <source>Became false at this moment.</source>
        <translation>Стал ложным в этот момент.</translation>
    </message>
    <message>
        <source>A derived fact: the Monitor derives it from what it believes when it plans.</source>
        <translation>Выводимый факт: Монитор выводит его из того, что считает, когда планирует.</translation>
    </message>
    <message>
        <source>The Monitor believes it false, but it holds in the world.</source>
        <translation>Монитор считает его ложным, но в мире он истинен.</translation>
    </message>
    <message>
        <source>The Monitor is sure of it, but it does not hold in the world.</source>
        <translation>Монитор в нём уверен, но в мире он ложен.</translation>
    </message>
    <message>
        <source>The Monitor is not sure of it (validity %1).</source>
        <translation>Монитор в нём не уверен (достоверность %1).</translation>
    </message>
    <message>
        <source>Whether the fact holds in the simulated world</source>
        <translation>Истинен ли факт в моделируемом мире</translation>
    </message>
    <message>
        <source>The validity the Monitor believes the fact at</source>
        <translation>Достоверность, с которой Монитор считает факт истинным</translation>
    </message>
    <message>
        <source>Fact</source>
        <translation>Факт</translation>
    </message>
    <message>
        <source>World</source>
        <translation>Мир</translation>
    </message>
    <message>
        <source>Monitor</source>
        <translation>Монитор</translation>
    </message>
</context>
<context>
    <name>sema::ui::sim::TraceModel</name>
    <message>
        <source>Where</source>
        <translation>Где</translation>
    </message>
    <message>
        <source>What happens</source>
        <translation>Что происходит</translation>
    </message>
</context>
</TS>
