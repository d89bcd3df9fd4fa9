-- A minimal, complete and VALID model in the paper's schema (Davydov & Platonov 2017),
-- as another tool would write it: the paper's tables and columns, no keys, no
-- constraints, no Sema extensions, IDs of its own (the root Терм is 10, ЭТО is 30).
-- `sema-cli check` must report nothing on it: no error, no warning.
-- tst_checkcases runs this file, then one case of cases.txt, and compares.
--
-- Terms 10-27 · predicates 30-34 · props 100-117 (ЭТО), 120-132 · groups 1-3 ·
-- rules 40-43 · scripts 60-61. Cases add terms from 200, predicates from 36,
-- props from 300, rules from 80, scripts from 90; 99 and 999 name nothing.
--
-- Volumes (объем): every leaf has a prop besides its ЭТО that tells it apart
-- (Стул-1 в Кухне, Стул-2 в Спальне, Открыта at two doors, Закрыта at one).

CREATE TABLE Terms (ID INTEGER, Name TEXT, "Desc" TEXT, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE TermTypes (TermTypeID INTEGER, TermID INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE PredicateTypes (ID INTEGER, Name TEXT);
CREATE TABLE Predicates (ID INTEGER, Name TEXT, "Desc" TEXT, TypeID INTEGER, TermCount INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE PredicateTerms (PredicateID INTEGER, TermNo INTEGER, TermID INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE Props (ID INTEGER, PredicateID INTEGER, TermNo INTEGER, TermID INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE PropGroups (GroupID INTEGER, PropID INTEGER, PropValidity INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE RuleTypes (ID INTEGER, Name TEXT);
CREATE TABLE Rules (ID INTEGER, Name TEXT, "Desc" TEXT, TypeID INTEGER, ParamCount INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE RuleVariables (RuleID INTEGER, VarNo INTEGER, VarTermID INTEGER, VarName TEXT, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE RuleStatementTypes (ID INTEGER, Name TEXT);
CREATE TABLE RuleStatements (RuleID INTEGER, TypeID INTEGER, PredicateNo INTEGER, PredicateID INTEGER, TermNo INTEGER, VarOrTerm INTEGER, VarName TEXT, TermID INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE Scripts (ID INTEGER, Name TEXT, "Desc" TEXT, StepCount INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE ScriptActions (ScriptID INTEGER, StepNo INTEGER, RuleOrScript INTEGER, RuleOrScriptID INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE ScriptActionTerms (ScriptID INTEGER, StepNo INTEGER, TermNo INTEGER, TermID INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);
CREATE TABLE ScriptConditions (ScriptID INTEGER, StepNo INTEGER, FactID INTEGER, Contr INTEGER, Deleted INTEGER, RecDate TEXT, RecUser TEXT);

INSERT INTO PredicateTypes VALUES (1, 'Свойство'), (2, 'Классификация'), (3, 'Состояние'), (4, 'Позиция'), (5, 'Принадлежность');
INSERT INTO RuleTypes VALUES (1, 'Логика'), (2, 'Действие'), (3, 'Событие');
INSERT INTO RuleStatementTypes VALUES (1, 'Предусловие'), (2, 'Эффект+'), (3, 'Эффект-');

-- Термы
INSERT INTO Terms VALUES
  (10, 'Терм', 'Корень классификации', 0, '2017-03-01T10:00:00Z', 'robot'),
  (11, 'Мебель', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (12, 'Шкаф', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (13, 'Шкаф-Платяной', 'Платяной шкаф в спальне', 0, '2017-03-01T10:00:00Z', 'robot'),
  (14, 'Стул', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (15, 'Переносимое', 'То, что человек может переставить', 0, '2017-03-01T10:00:00Z', 'robot'),
  (16, 'Стул-1', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (17, 'Стул-2', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (18, 'Помещение', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (19, 'Кухня', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (20, 'Коридор', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (21, 'Спальня', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (22, 'Дверь', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (23, 'Дверь-кухни', 'Между кухней и коридором', 0, '2017-03-01T10:00:00Z', 'robot'),
  (24, 'Дверь-спальни', 'Между коридором и спальней', 0, '2017-03-01T10:00:00Z', 'robot'),
  (25, 'Состояние', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (26, 'Открыта', '', 0, '2017-03-01T10:00:00Z', 'robot'),
  (27, 'Закрыта', '', 0, '2017-03-01T10:00:00Z', 'robot');

-- Предикаты
INSERT INTO Predicates VALUES
  (30, 'ЭТО', 'Классификация: слот 1 — подкласс слота 2', 2, 2, 0, NULL, 'robot'),
  (31, '_НАХОДИТСЯ-В_', '', 4, 2, 0, NULL, 'robot'),
  (32, '_СОЕДИНЯЕТ_', 'Дверь ведёт в помещение', 1, 2, 0, NULL, 'robot'),
  (33, '_НАХОДИТСЯ-В-СОСТОЯНИИ_', '', 3, 2, 0, NULL, 'robot'),
  (34, 'РБ-НАХОДИТСЯ-В_', 'Где РБ-2', 4, 1, 0, NULL, 'robot');
INSERT INTO PredicateTerms VALUES
  (30, 1, 10, 0, NULL, NULL), (30, 2, 10, 0, NULL, NULL),
  (31, 1, 11, 0, NULL, NULL), (31, 2, 18, 0, NULL, NULL),
  (32, 1, 22, 0, NULL, NULL), (32, 2, 18, 0, NULL, NULL),
  (33, 1, 22, 0, NULL, NULL), (33, 2, 25, 0, NULL, NULL),
  (34, 1, 18, 0, NULL, NULL);

-- Высказывания: классификация (ЭТО), props 100-117
INSERT INTO Props VALUES
  (100, 30, 1, 11, 0, NULL, NULL), (100, 30, 2, 10, 0, NULL, NULL), -- Мебель это Терм
  (101, 30, 1, 12, 0, NULL, NULL), (101, 30, 2, 11, 0, NULL, NULL), -- Шкаф это Мебель
  (102, 30, 1, 13, 0, NULL, NULL), (102, 30, 2, 12, 0, NULL, NULL), -- Шкаф-Платяной это Шкаф
  (103, 30, 1, 14, 0, NULL, NULL), (103, 30, 2, 11, 0, NULL, NULL), -- Стул это Мебель
  (104, 30, 1, 14, 0, NULL, NULL), (104, 30, 2, 15, 0, NULL, NULL), -- Стул это Переносимое
  (105, 30, 1, 15, 0, NULL, NULL), (105, 30, 2, 10, 0, NULL, NULL), -- Переносимое это Терм
  (106, 30, 1, 16, 0, NULL, NULL), (106, 30, 2, 14, 0, NULL, NULL), -- Стул-1 это Стул
  (107, 30, 1, 17, 0, NULL, NULL), (107, 30, 2, 14, 0, NULL, NULL), -- Стул-2 это Стул
  (108, 30, 1, 18, 0, NULL, NULL), (108, 30, 2, 10, 0, NULL, NULL), -- Помещение это Терм
  (109, 30, 1, 19, 0, NULL, NULL), (109, 30, 2, 18, 0, NULL, NULL), -- Кухня это Помещение
  (110, 30, 1, 20, 0, NULL, NULL), (110, 30, 2, 18, 0, NULL, NULL), -- Коридор это Помещение
  (111, 30, 1, 21, 0, NULL, NULL), (111, 30, 2, 18, 0, NULL, NULL), -- Спальня это Помещение
  (112, 30, 1, 22, 0, NULL, NULL), (112, 30, 2, 10, 0, NULL, NULL), -- Дверь это Терм
  (113, 30, 1, 23, 0, NULL, NULL), (113, 30, 2, 22, 0, NULL, NULL), -- Дверь-кухни это Дверь
  (114, 30, 1, 24, 0, NULL, NULL), (114, 30, 2, 22, 0, NULL, NULL), -- Дверь-спальни это Дверь
  (115, 30, 1, 25, 0, NULL, NULL), (115, 30, 2, 10, 0, NULL, NULL), -- Состояние это Терм
  (116, 30, 1, 26, 0, NULL, NULL), (116, 30, 2, 25, 0, NULL, NULL), -- Открыта это Состояние
  (117, 30, 1, 27, 0, NULL, NULL), (117, 30, 2, 25, 0, NULL, NULL); -- Закрыта это Состояние

-- Высказывания: факты среды, props 120-132
INSERT INTO Props VALUES
  (120, 31, 1, 13, 0, NULL, NULL), (120, 31, 2, 21, 0, NULL, NULL), -- _НАХОДИТСЯ-В_(Шкаф-Платяной, Спальня)
  (121, 31, 1, 16, 0, NULL, NULL), (121, 31, 2, 19, 0, NULL, NULL), -- _НАХОДИТСЯ-В_(Стул-1, Кухня)
  (122, 31, 1, 17, 0, NULL, NULL), (122, 31, 2, 21, 0, NULL, NULL), -- _НАХОДИТСЯ-В_(Стул-2, Спальня)
  (123, 32, 1, 23, 0, NULL, NULL), (123, 32, 2, 19, 0, NULL, NULL), -- _СОЕДИНЯЕТ_(Дверь-кухни, Кухня)
  (124, 32, 1, 23, 0, NULL, NULL), (124, 32, 2, 20, 0, NULL, NULL), -- _СОЕДИНЯЕТ_(Дверь-кухни, Коридор)
  (125, 32, 1, 24, 0, NULL, NULL), (125, 32, 2, 20, 0, NULL, NULL), -- _СОЕДИНЯЕТ_(Дверь-спальни, Коридор)
  (126, 32, 1, 24, 0, NULL, NULL), (126, 32, 2, 21, 0, NULL, NULL), -- _СОЕДИНЯЕТ_(Дверь-спальни, Спальня)
  (127, 33, 1, 23, 0, NULL, NULL), (127, 33, 2, 26, 0, NULL, NULL), -- _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)
  (128, 33, 1, 24, 0, NULL, NULL), (128, 33, 2, 27, 0, NULL, NULL), -- _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-спальни, Закрыта)
  (129, 33, 1, 24, 0, NULL, NULL), (129, 33, 2, 26, 0, NULL, NULL), -- _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-спальни, Открыта)
  (130, 34, 1, 19, 0, NULL, NULL), -- РБ-НАХОДИТСЯ-В_(Кухня)
  (131, 34, 1, 20, 0, NULL, NULL), -- РБ-НАХОДИТСЯ-В_(Коридор)
  (132, 34, 1, 21, 0, NULL, NULL); -- РБ-НАХОДИТСЯ-В_(Спальня)

-- TermTypes: the transitive closure of the ЭТО props, (ancestor, descendant), computed
INSERT INTO TermTypes VALUES
  (10, 11, 0, NULL, NULL),
  (10, 12, 0, NULL, NULL),
  (10, 13, 0, NULL, NULL),
  (10, 14, 0, NULL, NULL),
  (10, 15, 0, NULL, NULL),
  (10, 16, 0, NULL, NULL),
  (10, 17, 0, NULL, NULL),
  (10, 18, 0, NULL, NULL),
  (10, 19, 0, NULL, NULL),
  (10, 20, 0, NULL, NULL),
  (10, 21, 0, NULL, NULL),
  (10, 22, 0, NULL, NULL),
  (10, 23, 0, NULL, NULL),
  (10, 24, 0, NULL, NULL),
  (10, 25, 0, NULL, NULL),
  (10, 26, 0, NULL, NULL),
  (10, 27, 0, NULL, NULL),
  (11, 12, 0, NULL, NULL),
  (11, 13, 0, NULL, NULL),
  (11, 14, 0, NULL, NULL),
  (11, 16, 0, NULL, NULL),
  (11, 17, 0, NULL, NULL),
  (12, 13, 0, NULL, NULL),
  (14, 16, 0, NULL, NULL),
  (14, 17, 0, NULL, NULL),
  (15, 14, 0, NULL, NULL),
  (15, 16, 0, NULL, NULL),
  (15, 17, 0, NULL, NULL),
  (18, 19, 0, NULL, NULL),
  (18, 20, 0, NULL, NULL),
  (18, 21, 0, NULL, NULL),
  (22, 23, 0, NULL, NULL),
  (22, 24, 0, NULL, NULL),
  (25, 26, 0, NULL, NULL),
  (25, 27, 0, NULL, NULL);

-- Группы (PropGroups; the paper schema has no Groups table):
--   1 Стационарная-модель: classification and the fixed facts, all Facts (100);
--   2 Утро: РБ-2 in the kitchen, Дверь-кухни open, Дверь-спальни closed (80);
--   3 Вечер: РБ-2 in the corridor, Дверь-спальни open (60) or closed (40).
INSERT INTO PropGroups VALUES
  (1, 100, 100, 0, NULL, NULL),
  (1, 101, 100, 0, NULL, NULL),
  (1, 102, 100, 0, NULL, NULL),
  (1, 103, 100, 0, NULL, NULL),
  (1, 104, 100, 0, NULL, NULL),
  (1, 105, 100, 0, NULL, NULL),
  (1, 106, 100, 0, NULL, NULL),
  (1, 107, 100, 0, NULL, NULL),
  (1, 108, 100, 0, NULL, NULL),
  (1, 109, 100, 0, NULL, NULL),
  (1, 110, 100, 0, NULL, NULL),
  (1, 111, 100, 0, NULL, NULL),
  (1, 112, 100, 0, NULL, NULL),
  (1, 113, 100, 0, NULL, NULL),
  (1, 114, 100, 0, NULL, NULL),
  (1, 115, 100, 0, NULL, NULL),
  (1, 116, 100, 0, NULL, NULL),
  (1, 117, 100, 0, NULL, NULL),
  (1, 120, 100, 0, NULL, NULL),
  (1, 121, 100, 0, NULL, NULL),
  (1, 122, 100, 0, NULL, NULL),
  (1, 123, 100, 0, NULL, NULL),
  (1, 124, 100, 0, NULL, NULL),
  (1, 125, 100, 0, NULL, NULL),
  (1, 126, 100, 0, NULL, NULL),
  (2, 130, 100, 0, NULL, NULL),
  (2, 127, 100, 0, NULL, NULL),
  (2, 128, 80, 0, NULL, NULL),
  (3, 131, 100, 0, NULL, NULL),
  (3, 129, 60, 0, NULL, NULL),
  (3, 132, 0, 0, NULL, NULL),
  (3, 128, 40, 0, NULL, NULL);

-- Правила. No Threshold column: every rule has the default 50.
-- 40 Логика: Наследование-типа-терма (Терм ?x, Терм ?y, Терм ?z)
--    (Предусловие: ЭТО(Терм ?x, Терм ?y) ЭТО(Терм ?y, Терм ?z)) (Эффект+: ЭТО(Терм ?x, Терм ?z))
-- 41 Действие: Перемещение-РБ_из_в_через_ (Помещение ?x, Помещение ?y, Дверь ?d)
--    (Предусловие: РБ-НАХОДИТСЯ-В_(Помещение ?x) _СОЕДИНЯЕТ_(Дверь ?d, Помещение ?x)
--       _СОЕДИНЯЕТ_(Дверь ?d, Помещение ?y) _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?d, Открыта))
--    (Эффект+: РБ-НАХОДИТСЯ-В_(Помещение ?y)) (Эффект-: РБ-НАХОДИТСЯ-В_(Помещение ?x))
-- 42 Действие: Открывание-двери_ (Дверь ?d, Помещение ?x)
--    (Предусловие: РБ-НАХОДИТСЯ-В_(Помещение ?x) _СОЕДИНЯЕТ_(Дверь ?d, Помещение ?x)
--       _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?d, Закрыта))
--    (Эффект+: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?d, Открыта)) (Эффект-: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?d, Закрыта))
-- 43 Действие: Перенос-стула_из_в_ (Стул ?s, Помещение ?x, Помещение ?y)   (Стул is below the slot's Мебель)
--    (Предусловие: _НАХОДИТСЯ-В_(Стул ?s, Помещение ?x) РБ-НАХОДИТСЯ-В_(Помещение ?x))
--    (Эффект+: _НАХОДИТСЯ-В_(Стул ?s, Помещение ?y)) (Эффект-: _НАХОДИТСЯ-В_(Стул ?s, Помещение ?x))
INSERT INTO Rules VALUES
  (40, 'Наследование-типа-терма', 'Транзитивность классификации', 1, 3, 0, NULL, 'robot'),
  (41, 'Перемещение-РБ_из_в_через_', '', 2, 3, 0, NULL, 'robot'),
  (42, 'Открывание-двери_', 'Манипулятор открывает дверь', 2, 2, 0, NULL, 'robot'),
  (43, 'Перенос-стула_из_в_', '', 2, 3, 0, NULL, 'robot');
INSERT INTO RuleVariables VALUES
  (40, 1, 10, '?x', 0, NULL, NULL), (40, 2, 10, '?y', 0, NULL, NULL), (40, 3, 10, '?z', 0, NULL, NULL),
  (41, 1, 18, '?x', 0, NULL, NULL), (41, 2, 18, '?y', 0, NULL, NULL), (41, 3, 22, '?d', 0, NULL, NULL),
  (42, 1, 22, '?d', 0, NULL, NULL), (42, 2, 18, '?x', 0, NULL, NULL),
  (43, 1, 14, '?s', 0, NULL, NULL), (43, 2, 18, '?x', 0, NULL, NULL), (43, 3, 18, '?y', 0, NULL, NULL);
-- RuleStatements (RuleID, TypeID, PredicateNo, PredicateID, TermNo, VarOrTerm, VarName, TermID, …)
INSERT INTO RuleStatements VALUES
  (40, 1, 1, 30, 1, 1, '?x', 10, 0, NULL, NULL), (40, 1, 1, 30, 2, 1, '?y', 10, 0, NULL, NULL),
  (40, 1, 2, 30, 1, 1, '?y', 10, 0, NULL, NULL), (40, 1, 2, 30, 2, 1, '?z', 10, 0, NULL, NULL),
  (40, 2, 1, 30, 1, 1, '?x', 10, 0, NULL, NULL), (40, 2, 1, 30, 2, 1, '?z', 10, 0, NULL, NULL),

  (41, 1, 1, 34, 1, 1, '?x', 18, 0, NULL, NULL),
  (41, 1, 2, 32, 1, 1, '?d', 22, 0, NULL, NULL), (41, 1, 2, 32, 2, 1, '?x', 18, 0, NULL, NULL),
  (41, 1, 3, 32, 1, 1, '?d', 22, 0, NULL, NULL), (41, 1, 3, 32, 2, 1, '?y', 18, 0, NULL, NULL),
  (41, 1, 4, 33, 1, 1, '?d', 22, 0, NULL, NULL), (41, 1, 4, 33, 2, 0, '', 26, 0, NULL, NULL),
  (41, 2, 1, 34, 1, 1, '?y', 18, 0, NULL, NULL),
  (41, 3, 1, 34, 1, 1, '?x', 18, 0, NULL, NULL),

  (42, 1, 1, 34, 1, 1, '?x', 18, 0, NULL, NULL),
  (42, 1, 2, 32, 1, 1, '?d', 22, 0, NULL, NULL), (42, 1, 2, 32, 2, 1, '?x', 18, 0, NULL, NULL),
  (42, 1, 3, 33, 1, 1, '?d', 22, 0, NULL, NULL), (42, 1, 3, 33, 2, 0, '', 27, 0, NULL, NULL),
  (42, 2, 1, 33, 1, 1, '?d', 22, 0, NULL, NULL), (42, 2, 1, 33, 2, 0, '', 26, 0, NULL, NULL),
  (42, 3, 1, 33, 1, 1, '?d', 22, 0, NULL, NULL), (42, 3, 1, 33, 2, 0, '', 27, 0, NULL, NULL),

  (43, 1, 1, 31, 1, 1, '?s', 14, 0, NULL, NULL), (43, 1, 1, 31, 2, 1, '?x', 18, 0, NULL, NULL),
  (43, 1, 2, 34, 1, 1, '?x', 18, 0, NULL, NULL),
  (43, 2, 1, 31, 1, 1, '?s', 14, 0, NULL, NULL), (43, 2, 1, 31, 2, 1, '?y', 18, 0, NULL, NULL),
  (43, 3, 1, 31, 1, 1, '?s', 14, 0, NULL, NULL), (43, 3, 1, 31, 2, 1, '?x', 18, 0, NULL, NULL);

-- Сценарии
-- 60 Переход-в-спальню (Предусловие: РБ-НАХОДИТСЯ-В_(Кухня) _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-кухни, Открыта)*)
--    (1: Перемещение-РБ_из_в_через_(Кухня, Коридор, Дверь-кухни) РБ-НАХОДИТСЯ-В_(Коридор))
--    (2: План: Вход-в-спальню РБ-НАХОДИТСЯ-В_(Спальня))
-- 61 Вход-в-спальню (Предусловие: РБ-НАХОДИТСЯ-В_(Коридор) _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-спальни, Закрыта))
--    (1: Открывание-двери_(Дверь-спальни, Коридор) _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь-спальни, Открыта)*)
--    (2: Перемещение-РБ_из_в_через_(Коридор, Спальня, Дверь-спальни) РБ-НАХОДИТСЯ-В_(Спальня))
INSERT INTO Scripts VALUES
  (60, 'Переход-в-спальню', 'Из кухни через коридор в спальню', 2, 0, NULL, 'robot'),
  (61, 'Вход-в-спальню', '', 2, 0, NULL, 'robot');
INSERT INTO ScriptActions VALUES
  (60, 1, 0, 41, 0, NULL, NULL), (60, 2, 1, 61, 0, NULL, NULL),
  (61, 1, 0, 42, 0, NULL, NULL), (61, 2, 0, 41, 0, NULL, NULL);
INSERT INTO ScriptActionTerms VALUES
  (60, 1, 1, 19, 0, NULL, NULL), (60, 1, 2, 20, 0, NULL, NULL), (60, 1, 3, 23, 0, NULL, NULL),
  (61, 1, 1, 24, 0, NULL, NULL), (61, 1, 2, 20, 0, NULL, NULL),
  (61, 2, 1, 20, 0, NULL, NULL), (61, 2, 2, 21, 0, NULL, NULL), (61, 2, 3, 24, 0, NULL, NULL);
INSERT INTO ScriptConditions VALUES
  (60, 0, 130, 0, 0, NULL, NULL), (60, 0, 127, 1, 0, NULL, NULL),
  (60, 1, 131, 0, 0, NULL, NULL),
  (60, 2, 132, 0, 0, NULL, NULL),
  (61, 0, 131, 0, 0, NULL, NULL), (61, 0, 128, 0, 0, NULL, NULL),
  (61, 1, 129, 1, 0, NULL, NULL),
  (61, 2, 132, 0, 0, NULL, NULL);
