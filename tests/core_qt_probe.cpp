// Must fail to compile: core's include path and definitions do not reach Qt.
#include <QtCore/QString>
int probe() { return QString("x").size(); }
