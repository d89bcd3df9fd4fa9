// sema-gen-planning: planning benchmarks as text-notation models (docs/notation.md),
// loadable with `sema-cli init X.db && sema-cli load X.db FILE.txt`, each with one task.
//
//   apartment --layout chain|grid --rooms N --task navigate|fetch
//       N rooms (a chain, or a grid of R×C rooms, R the largest divisor of N
//       with R ≤ √N), 3 positions per room, a door between adjacent rooms,
//       every third door closed but openable. The robot's rules are the
//       sample's (samples/apartment.txt): moving between positions and doors,
//       through open doors, opening a closed door with a lever handle.
//       navigate: from a position of the first room to one of the last.
//       fetch: a cup in the middle room (in room order) to be carried to the
//       last room, with a pick/put pair of rules for the manipulator.
//   gripper --balls N
//       The classic gripper domain (IPC 1998): two rooms, two grippers, all
//       N balls from room А to room Б.
//
// Every fact is certain (validity 100), so thresholds change nothing and the
// planner searches one validity bound. The output depends on the options only.
#include <QByteArrayList>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QSet>

#include <cstdio>
#include <vector>

namespace {

// The sample's predicates and navigation rules, verbatim.
const char *const apartmentPredicates = R"(Предикаты:
  Свойство _ИМЕЕТ_=_(Терм, Признак, Значение) "Терм имеет Признак, равный Значению"
  Свойство _ИМЕЕТ_>_(Терм, Признак, Значение) "Терм имеет Признак больше Значения"
  Состояние _НАХОДИТСЯ-В-СОСТОЯНИИ_(Объект, Состояние-объекта) "Дверь, окно или освещение в данном состоянии"
  Позиция _НАХОДИТСЯ-В_(Элемент-среды, Помещение) "Объект или позиция находится в помещении"
  Позиция _НАХОДИТСЯ-НА_(Объект, Позиция) "Объект занимает позицию"
  Позиция _СОЕДИНЯЕТ_(Дверь, Помещение, Помещение) "Через дверь можно пройти из первого помещения во второе"
  Позиция РБ-НАХОДИТСЯ-НА_(Позиция) "РБ-2 стоит на позиции"
  Позиция РБ-НАХОДИТСЯ-В_(Помещение) "РБ-2 находится в помещении"
  Позиция РБ-НАХОДИТСЯ-У_(Дверь) "РБ-2 стоит у двери"
)";

const char *const navigationRules = R"(Действие: Движение-РБ-в_от_до_
(Параметры: Помещение ?п, Позиция ?от, Дверь ?до)
(Предусловие:
  РБ-НАХОДИТСЯ-В_(Помещение ?п)
  РБ-НАХОДИТСЯ-НА_(Позиция ?от)
  _НАХОДИТСЯ-В_(Позиция ?от, Помещение ?п)
  _НАХОДИТСЯ-В_(Дверь ?до, Помещение ?п))
(Эффект+: РБ-НАХОДИТСЯ-У_(Дверь ?до))
(Эффект-: РБ-НАХОДИТСЯ-НА_(Позиция ?от))
(Порог: 50)

Действие: Движение-РБ-из_в_через_
(Параметры: Помещение ?из, Помещение ?в, Дверь ?д)
(Предусловие:
  РБ-НАХОДИТСЯ-В_(Помещение ?из)
  РБ-НАХОДИТСЯ-У_(Дверь ?д)
  _СОЕДИНЯЕТ_(Дверь ?д, Помещение ?из, Помещение ?в)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?д, Открыта)
  _ИМЕЕТ_>_(Дверь ?д, Ширина, 60-см))
(Эффект+: РБ-НАХОДИТСЯ-В_(Помещение ?в))
(Эффект-: РБ-НАХОДИТСЯ-В_(Помещение ?из))
(Порог: 50)

Действие: Движение-РБ-в_от-двери_до-позиции_
(Параметры: Помещение ?п, Дверь ?от, Позиция ?до)
(Предусловие:
  РБ-НАХОДИТСЯ-В_(Помещение ?п)
  РБ-НАХОДИТСЯ-У_(Дверь ?от)
  _НАХОДИТСЯ-В_(Дверь ?от, Помещение ?п)
  _НАХОДИТСЯ-В_(Позиция ?до, Помещение ?п))
(Эффект+: РБ-НАХОДИТСЯ-НА_(Позиция ?до))
(Эффект-: РБ-НАХОДИТСЯ-У_(Дверь ?от))
(Порог: 50)

Действие: Движение-РБ-в_от-двери_до-двери_
(Параметры: Помещение ?п, Дверь ?от, Дверь ?до)
(Предусловие:
  РБ-НАХОДИТСЯ-В_(Помещение ?п)
  РБ-НАХОДИТСЯ-У_(Дверь ?от)
  _НАХОДИТСЯ-В_(Дверь ?от, Помещение ?п)
  _НАХОДИТСЯ-В_(Дверь ?до, Помещение ?п))
(Эффект+: РБ-НАХОДИТСЯ-У_(Дверь ?до))
(Эффект-: РБ-НАХОДИТСЯ-У_(Дверь ?от))
(Порог: 50)

Действие: Движение-РБ-в_от_до-позиции_
(Параметры: Помещение ?п, Позиция ?от, Позиция ?до)
(Предусловие:
  РБ-НАХОДИТСЯ-В_(Помещение ?п)
  РБ-НАХОДИТСЯ-НА_(Позиция ?от)
  _НАХОДИТСЯ-В_(Позиция ?от, Помещение ?п)
  _НАХОДИТСЯ-В_(Позиция ?до, Помещение ?п))
(Эффект+: РБ-НАХОДИТСЯ-НА_(Позиция ?до))
(Эффект-: РБ-НАХОДИТСЯ-НА_(Позиция ?от))
(Порог: 50)

Действие: Открывание-двери_
(Параметры: Дверь ?д)
(Предусловие:
  РБ-НАХОДИТСЯ-У_(Дверь ?д)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?д, Закрыта)
  _ИМЕЕТ_=_(Дверь ?д, Ручка, Ручка-нажимная))
(Эффект+: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?д, Открыта))
(Эффект-: _НАХОДИТСЯ-В-СОСТОЯНИИ_(Дверь ?д, Закрыта))
(Порог: 60)
)";

// Fetching: the manipulator holds one object at a time (gripper-like).
const char *const fetchRules = R"(Действие: Взятие-предмета_с-позиции_
(Параметры: Предмет ?о, Позиция ?п, Манипулятор-РБ-2)
(Предусловие:
  РБ-НАХОДИТСЯ-НА_(Позиция ?п)
  _НАХОДИТСЯ-НА_(Предмет ?о, Позиция ?п)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Манипулятор-РБ-2, Свободен))
(Эффект+:
  РБ-ДЕРЖИТ_(Предмет ?о)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Манипулятор-РБ-2, Занят))
(Эффект-:
  _НАХОДИТСЯ-НА_(Предмет ?о, Позиция ?п)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Манипулятор-РБ-2, Свободен))
(Порог: 50)

Действие: Установка-предмета_на-позицию_
(Параметры: Предмет ?о, Позиция ?п, Манипулятор-РБ-2)
(Предусловие:
  РБ-НАХОДИТСЯ-НА_(Позиция ?п)
  РБ-ДЕРЖИТ_(Предмет ?о))
(Эффект+:
  _НАХОДИТСЯ-НА_(Предмет ?о, Позиция ?п)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Манипулятор-РБ-2, Свободен))
(Эффект-:
  РБ-ДЕРЖИТ_(Предмет ?о)
  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Манипулятор-РБ-2, Занят))
(Порог: 50)
)";

struct Room
{
    QByteArray name, suffix;
};

class Apartment
{
public:
    Apartment(bool grid, int rooms, bool fetch)
        : m_fetch(fetch)
    {
        m_rows = 1;
        if (grid)
            for (int r = 1; r * r <= rooms; ++r)
                if (rooms % r == 0)
                    m_rows = r;
        m_cols = rooms / m_rows;
        for (int r = 0; r < m_rows; ++r)
            for (int c = 0; c < m_cols; ++c) {
                const QByteArray suffix =
                    grid ? QByteArray::number(r + 1) + '-' + QByteArray::number(c + 1)
                         : QByteArray::number(c + 1);
                m_rooms.push_back({"Комната-" + suffix, suffix});
            }
    }

    QByteArray text() const;

private:
    int index(int r, int c) const { return r * m_cols + c; }
    QByteArray position(int room, int k) const
    {
        return "Позиция-" + m_rooms[std::size_t(room)].suffix + '-' + QByteArray::number(k);
    }

    bool m_fetch;
    int m_rows = 1, m_cols = 1;
    std::vector<Room> m_rooms;
};

QByteArray Apartment::text() const
{
    // Doors between rooms adjacent in a row or a column, in a fixed order.
    std::vector<std::pair<int, int>> doors;
    for (int r = 0; r < m_rows; ++r)
        for (int c = 0; c < m_cols; ++c) {
            if (c + 1 < m_cols)
                doors.emplace_back(index(r, c), index(r, c + 1));
            if (r + 1 < m_rows)
                doors.emplace_back(index(r, c), index(r + 1, c));
        }
    auto doorName = [&](std::size_t k) -> QByteArray {
        return "Дверь-" + m_rooms[std::size_t(doors[k].first)].suffix + "-" +
               m_rooms[std::size_t(doors[k].second)].suffix;
    };
    const int n = int(m_rooms.size());
    const int itemRoom = n / 2;

    QByteArray out = "# sema-gen-planning: квартира, " + QByteArray::number(n) + " помещений (" +
                     QByteArray::number(m_rows) + "×" + QByteArray::number(m_cols) + "), " +
                     QByteArray::number(qint64(doors.size())) + " дверей; задача " +
                     (m_fetch ? "Доставка" : "Навигация") + "\n\n";
    out += apartmentPredicates;
    if (m_fetch)
        out += "  Принадлежность РБ-ДЕРЖИТ_(Предмет) \"РБ-2 держит предмет манипулятором\"\n";

    QByteArrayList types = {"Элемент-среды это Терм",
                            "Объект это Элемент-среды",
                            "Позиция это Элемент-среды",
                            "Помещение это Терм",
                            "Комната это Помещение",
                            "Дверь это Объект",
                            "Признак это Терм",
                            "Значение это Терм",
                            "Ручка это Признак",
                            "Ширина это Признак",
                            "Ручка-нажимная это Ручка",
                            "Ручка-нажимная это Значение",
                            "60-см это Ширина",
                            "60-см это Значение",
                            "80-см это Ширина",
                            "80-см это Значение",
                            "Состояние-объекта это Терм",
                            "Состояние-двери это Состояние-объекта",
                            "Открыта это Состояние-двери",
                            "Закрыта это Состояние-двери"};
    if (m_fetch)
        types << "Предмет это Объект"
              << "Чашка это Предмет"
              << "Деталь это Объект"
              << "Манипулятор-РБ-2 это Деталь"
              << "Состояние-манипулятора это Состояние-объекта"
              << "Свободен это Состояние-манипулятора"
              << "Занят это Состояние-манипулятора";
    QByteArrayList facts;
    for (int i = 0; i < n; ++i) {
        types << m_rooms[std::size_t(i)].name + " это Комната";
        for (int k = 1; k <= 3; ++k) {
            types << position(i, k) + " это Позиция";
            facts << "_НАХОДИТСЯ-В_(" + position(i, k) + ", " + m_rooms[std::size_t(i)].name + ")";
        }
    }
    for (std::size_t k = 0; k < doors.size(); ++k) {
        const QByteArray d = doorName(k), a = m_rooms[std::size_t(doors[k].first)].name,
                         b = m_rooms[std::size_t(doors[k].second)].name;
        types << d + " это Дверь";
        facts << "_НАХОДИТСЯ-В_(" + d + ", " + a + ")"
              << "_НАХОДИТСЯ-В_(" + d + ", " + b + ")"
              << "_СОЕДИНЯЕТ_(" + d + ", " + a + ", " + b + ")"
              << "_СОЕДИНЯЕТ_(" + d + ", " + b + ", " + a + ")"
              << "_ИМЕЕТ_=_(" + d + ", Ручка, Ручка-нажимная)"
              << "_ИМЕЕТ_=_(" + d + ", Ширина, 80-см)"
              << "_ИМЕЕТ_>_(" + d + ", Ширина, 60-см)"
              << "_НАХОДИТСЯ-В-СОСТОЯНИИ_(" + d + (k % 3 == 2 ? ", Закрыта)" : ", Открыта)");
    }
    if (m_fetch)
        facts << "_НАХОДИТСЯ-НА_(Чашка, " + position(itemRoom, 2) + ")";

    out += "\nТермы:\n";
    QSet<QByteArray> listed; // a term with two parents is listed once
    for (const QByteArray &t : std::as_const(types))
        if (const QByteArray name = t.left(t.indexOf(" это ")); !listed.contains(name)) {
            listed.insert(name);
            out += "  " + name + '\n';
        }
    out += "\nГруппа: Квартира \"Классификация и постоянные факты\"\n";
    for (const QByteArray &t : std::as_const(types))
        out += "  " + t + '\n';
    for (const QByteArray &f : std::as_const(facts))
        out += "  " + f + '\n';
    out += "\nГруппа: Старт \"РБ-2 в первой комнате\"\n";
    out += "  РБ-НАХОДИТСЯ-НА_(" + position(0, 1) + ")\n";
    out += "  РБ-НАХОДИТСЯ-В_(" + m_rooms.front().name + ")\n";
    if (m_fetch)
        out += "  _НАХОДИТСЯ-В-СОСТОЯНИИ_(Манипулятор-РБ-2, Свободен)\n";
    out += '\n';
    out += navigationRules;
    if (m_fetch)
        out += QByteArray("\n") + fetchRules;
    out += "\nЗадача: ";
    if (m_fetch)
        out += "Доставка \"Чашку из средней комнаты — в последнюю\"\n(Контекст: Квартира, "
               "Старт)\n(Цель: _НАХОДИТСЯ-НА_(Чашка, " +
               position(n - 1, 3) + "))\n";
    else
        out += "Навигация \"Из первой комнаты в последнюю\"\n(Контекст: Квартира, Старт)\n(Цель: "
               "РБ-НАХОДИТСЯ-НА_(" +
               position(n - 1, 3) + "))\n";
    out += "(Ожидание: план)\n";
    return out;
}

QByteArray gripper(int balls)
{
    QByteArray out = "# sema-gen-planning: gripper (IPC 1998), " + QByteArray::number(balls) +
                     " мячей; задача Все-мячи-в-Б\n\n";
    out += "Предикаты:\n"
           "  Позиция РОБОТ-В_(Комната) \"at-robby\"\n"
           "  Позиция _В-КОМНАТЕ_(Мяч, Комната) \"at\"\n"
           "  Состояние _СВОБОДЕН_(Захват) \"free\"\n"
           "  Принадлежность _ДЕРЖИТ_(Захват, Мяч) \"carry\"\n\n"
           "Термы:\n  Комната\n  Мяч\n  Захват\n  Комната-А\n  Комната-Б\n  Захват-левый\n"
           "  Захват-правый\n";
    for (int i = 1; i <= balls; ++i)
        out += "  Мяч-" + QByteArray::number(i) + '\n';
    out += "\nГруппа: Старт\n  Комната это Терм\n  Мяч это Терм\n  Захват это Терм\n"
           "  Комната-А это Комната\n  Комната-Б это Комната\n  Захват-левый это Захват\n"
           "  Захват-правый это Захват\n";
    for (int i = 1; i <= balls; ++i)
        out += "  Мяч-" + QByteArray::number(i) + " это Мяч\n";
    out += "  РОБОТ-В_(Комната-А)\n  _СВОБОДЕН_(Захват-левый)\n  _СВОБОДЕН_(Захват-правый)\n";
    for (int i = 1; i <= balls; ++i)
        out += "  _В-КОМНАТЕ_(Мяч-" + QByteArray::number(i) + ", Комната-А)\n";
    out += R"(
Действие: Переезд_из_в_
(Параметры: Комната ?из, Комната ?в)
(Предусловие: РОБОТ-В_(Комната ?из))
(Эффект+: РОБОТ-В_(Комната ?в))
(Эффект-: РОБОТ-В_(Комната ?из))

Действие: Взятие_в_захватом_
(Параметры: Мяч ?м, Комната ?к, Захват ?з)
(Предусловие:
  _В-КОМНАТЕ_(Мяч ?м, Комната ?к)
  РОБОТ-В_(Комната ?к)
  _СВОБОДЕН_(Захват ?з))
(Эффект+: _ДЕРЖИТ_(Захват ?з, Мяч ?м))
(Эффект-:
  _В-КОМНАТЕ_(Мяч ?м, Комната ?к)
  _СВОБОДЕН_(Захват ?з))

Действие: Опускание_в_захватом_
(Параметры: Мяч ?м, Комната ?к, Захват ?з)
(Предусловие:
  _ДЕРЖИТ_(Захват ?з, Мяч ?м)
  РОБОТ-В_(Комната ?к))
(Эффект+:
  _В-КОМНАТЕ_(Мяч ?м, Комната ?к)
  _СВОБОДЕН_(Захват ?з))
(Эффект-: _ДЕРЖИТ_(Захват ?з, Мяч ?м))

Задача: Все-мячи-в-Б "Перенести все мячи из комнаты А в комнату Б"
(Контекст: Старт)
(Цель:
)";
    for (int i = 1; i <= balls; ++i)
        out += "  _В-КОМНАТЕ_(Мяч-" + QByteArray::number(i) + ", Комната-Б)\n";
    out += "  )\n(Ожидание: план)\n";
    return out;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("sema-gen-planning"));
    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("Writes a planning benchmark as a Sema model in the text notation:\n"
                       "  apartment --layout chain|grid --rooms N --task navigate|fetch\n"
                       "  gripper --balls N"));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("family"), QStringLiteral("apartment or gripper"));
    p.addOption({QStringLiteral("layout"), QStringLiteral("chain or grid (default chain)."),
                 QStringLiteral("LAYOUT"), QStringLiteral("chain")});
    p.addOption({QStringLiteral("rooms"), QStringLiteral("Rooms, 2 to 1024 (default 4)."),
                 QStringLiteral("N"), QStringLiteral("4")});
    p.addOption({QStringLiteral("task"), QStringLiteral("navigate or fetch (default navigate)."),
                 QStringLiteral("TASK"), QStringLiteral("navigate")});
    p.addOption({QStringLiteral("balls"), QStringLiteral("gripper: balls, 1 to 100 (default 4)."),
                 QStringLiteral("N"), QStringLiteral("4")});
    p.addOption({{QStringLiteral("o"), QStringLiteral("out")},
                 QStringLiteral("Write to FILE instead of stdout."),
                 QStringLiteral("FILE")});
    p.process(app);

    auto usage = [](const char *message) {
        std::fprintf(stderr, "sema-gen-planning: %s (see --help)\n", message);
        return 2;
    };
    const QStringList args = p.positionalArguments();
    if (args.size() != 1)
        return usage("expected one family: apartment or gripper");
    bool ok = false;
    QByteArray text;
    if (args[0] == QLatin1String("apartment")) {
        const int rooms = p.value(QStringLiteral("rooms")).toInt(&ok);
        const QString layout = p.value(QStringLiteral("layout")),
                      task = p.value(QStringLiteral("task"));
        if (!ok || rooms < 2 || rooms > 1024)
            return usage("--rooms takes a number from 2 to 1024");
        if (layout != QLatin1String("chain") && layout != QLatin1String("grid"))
            return usage("--layout takes chain or grid");
        if (task != QLatin1String("navigate") && task != QLatin1String("fetch"))
            return usage("--task takes navigate or fetch");
        text = Apartment(layout == QLatin1String("grid"), rooms, task == QLatin1String("fetch"))
                   .text();
    } else if (args[0] == QLatin1String("gripper")) {
        const int balls = p.value(QStringLiteral("balls")).toInt(&ok);
        if (!ok || balls < 1 || balls > 100)
            return usage("--balls takes a number from 1 to 100");
        text = gripper(balls);
    } else {
        return usage("expected one family: apartment or gripper");
    }

    QFile out;
    if (p.isSet(QStringLiteral("out"))) {
        out.setFileName(p.value(QStringLiteral("out")));
        if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            std::fprintf(stderr, "sema-gen-planning: %s: %s\n", qPrintable(out.fileName()),
                         qPrintable(out.errorString()));
            return 2;
        }
    } else if (!out.open(stdout, QIODevice::WriteOnly)) {
        std::fprintf(stderr, "sema-gen-planning: cannot write to stdout\n");
        return 2;
    }
    if (out.write(text) != text.size() || !out.flush()) {
        std::fprintf(stderr, "sema-gen-planning: %s\n", qPrintable(out.errorString()));
        return 2;
    }
    return 0;
}
