#include "studio/StudioMain.h"

int main(int argc, char **argv)
{
    return patrol::studio::runStudio(argc, argv);
}
