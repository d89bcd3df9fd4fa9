-- The paper's schema (Davydov & Platonov 2017) as another tool would write it:
-- the paper's tables and columns, no keys, no constraints, no Sema extensions,
-- and the service rows. Tests build paper-schema databases from it.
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
INSERT INTO PredicateTypes VALUES (1,'Свойство'),(2,'Классификация'),(3,'Состояние'),(4,'Позиция'),(5,'Принадлежность');
INSERT INTO RuleTypes VALUES (1,'Логика'),(2,'Действие'),(3,'Событие');
INSERT INTO RuleStatementTypes VALUES (1,'Предусловие'),(2,'Эффект+'),(3,'Эффект-');
